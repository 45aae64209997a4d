// Running an external command (sbatch, squeue, ...) and reading what it prints.
#pragma once

#include <string>
#include <vector>

namespace armswing::experiment {

// What a command did: its exit status (−1: it could not be started, 128 + N: killed by signal N)
// and its standard output and error, interleaved as printed.
struct CommandOutput {
  // Exit status.
  int exit_status = -1;
  // stdout and stderr.
  std::string text;
};

// Runs `argv` (argv[0] looked up in PATH) with stdin from /dev/null and waits for it.
CommandOutput runCommand(const std::vector<std::string>& argv);

}  // namespace armswing::experiment
