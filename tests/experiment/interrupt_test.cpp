// Ctrl-C in a sweep: the command exits 130, finished points keep their run directories, the
// table is written, and no half-written run directory is left.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

namespace {

namespace fs = std::filesystem;

TEST(Interrupt, CtrlCInASweepKeepsFinishedPointsAndLeavesNothingHalfWritten) {
  const fs::path out = fs::temp_directory_path() / ("armswing_interrupt_" + std::to_string(::getpid()));
  const std::string config = std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::setpgid(0, 0);  // its own process group, as a terminal's foreground job
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, STDOUT_FILENO);
    ::dup2(devnull, STDERR_FILENO);
    ::execl(ARMSWING_BINARY, "armswing", "sweep", "--config", config.c_str(), "--set", "gait.steps=4", "--vary",
            "ground.friction=0.3,0.5,0.7,0.9,1.0", "--jobs", "1", "--out", out.c_str(), nullptr);
    ::_exit(127);
  }
  ::setpgid(child, child);
  // Wait until the first point has finished, then press Ctrl-C (SIGINT to the whole group).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out / "points" / "0000_ground.friction=0.3" / "summary.json") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(fs::exists(out / "points" / "0000_ground.friction=0.3" / "summary.json"));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the next walk is under way
  ::kill(-child, SIGINT);
  int raw = 0;
  ::waitpid(child, &raw, 0);
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 130);
  EXPECT_TRUE(fs::exists(out / "study.csv"));
  EXPECT_TRUE(fs::exists(out / "study.json"));
  int finished = 0;
  for (const auto& entry : fs::directory_iterator(out / "points")) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".partial"), std::string::npos) << name;  // no staging directory left
    if (name.find("_ground.friction=") == 4) {
      EXPECT_TRUE(fs::exists(entry.path() / "summary.json")) << name;  // only complete runs exist
      ++finished;
    }
  }
  EXPECT_GE(finished, 1);
  EXPECT_LT(finished, 5);
  fs::remove_all(out);
}

}  // namespace
