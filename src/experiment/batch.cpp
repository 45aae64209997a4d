#include "experiment/batch.hpp"

#include <cerrno>

#include "experiment/interrupt.hpp"
#include "experiment/walk_progress.hpp"

#include <signal.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

extern char** environ;

namespace armswing::experiment {

namespace fs = std::filesystem;

namespace {

// Seconds a walk told to stop at its time-out gets to clean up before it is killed.
constexpr double kKillGrace_s = 10.0;

// Starts `armswing walk <args> --out <dir>` with output to `log`; returns the child's pid.
pid_t spawnWalk(const BatchJob& job, const std::string& log) {
  std::vector<std::string> argv_s = {"armswing", "walk"};
  argv_s.insert(argv_s.end(), job.args.begin(), job.args.end());
  argv_s.push_back("--out");
  argv_s.push_back(job.out_dir);
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start a walk process for '" + job.label + "'");
  return pid;
}

// Sends SIGTERM to each walk of `running` that has run longer than `timeout_s` (marking it timed
// out), and SIGKILL to one still running kKillGrace_s after that.
template <class RunningMap>
void stopOverdueWalks(RunningMap& running, double timeout_s) {
  const auto now = std::chrono::steady_clock::now();
  for (auto& [pid, walk] : running) {
    const double age = std::chrono::duration<double>(now - walk.started).count();
    if (age > timeout_s && !walk.timed_out) {
      walk.timed_out = true;
      ::kill(pid, SIGTERM);
    } else if (age > timeout_s + kKillGrace_s) {
      ::kill(pid, SIGKILL);
    }
  }
}

}  // namespace

std::vector<int> runBatch(const std::vector<BatchJob>& jobs, int parallel, const std::string& log_dir, bool progress,
                          double timeout_s) {
  fs::create_directories(log_dir);
  std::vector<int> status(jobs.size(), -1);
  // The running walks: their job, when they started, and whether they were told to stop.
  struct Running {
    size_t job;
    std::chrono::steady_clock::time_point started;
    bool timed_out = false;
  };
  std::map<pid_t, Running> running;
  size_t next = 0, done = 0;
  WalkProgress bar(jobs.size());
  while (done < jobs.size()) {
    // Interrupted: start nothing new; the running walks got the signal too and clean up.
    if (interruptRequested()) next = jobs.size();
    if (running.empty() && next == jobs.size()) break;
    while (next < jobs.size() && static_cast<int>(running.size()) < std::max(1, parallel)) {
      const pid_t pid = spawnWalk(jobs[next], (fs::path(log_dir) / (jobs[next].label + ".log")).string());
      running[pid] = {next, std::chrono::steady_clock::now()};
      ++next;
    }
    int raw = 0;
    const pid_t pid = ::waitpid(-1, &raw, timeout_s > 0 ? WNOHANG : 0);
    if (pid < 0 && errno == EINTR) continue;
    if (pid < 0) throw std::runtime_error("lost track of the walk processes");
    if (pid == 0) {
      stopOverdueWalks(running, timeout_s);
      ::usleep(20000);
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    status[it->second.job] = it->second.timed_out ? kTimedOutStatus
                             : WIFEXITED(raw)     ? WEXITSTATUS(raw)
                                                  : 128 + WTERMSIG(raw);
    running.erase(it);
    ++done;
    if (progress) bar.show(done);
  }
  if (progress) bar.finish(done);
  return status;
}

nlohmann::json readSummary(const std::string& run_dir) {
  const fs::path path = fs::path(run_dir) / "summary.json";
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read '" + path.string() + "'");
  return nlohmann::json::parse(f);
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp);
    f << text;
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write '" + path + "' (disk full or not writable?)");
    }
  }
  fs::rename(tmp, path);
}

}  // namespace armswing::experiment
