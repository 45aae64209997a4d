// Runs the built `armswing` executable as a user would, for tests of the command line.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace armswing::test {

// Output (stdout + stderr) and exit status of one command.
struct CommandResult {
  std::string output;
  int status;
};

// `armswing <args>` (ARMSWING_BINARY), its output captured; status −1 if it did not exit.
inline CommandResult runArmswing(const std::string& args) {
  const std::string cmd = std::string(ARMSWING_BINARY) + " " + args + " 2>&1";
  std::FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int raw = pipe ? ::pclose(pipe) : -1;
  return {out, raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1};
}

}  // namespace armswing::test
