#include "experiment/batch.hpp"

#include <cerrno>

#include "experiment/interrupt.hpp"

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

// Shows `done` of `total` walks after `elapsed` s with an ETA on stderr: one line redrawn in place
// on a terminal; otherwise a plain line at the first and last walk and at most every 10 s between
// (`last_line`: when the last plain line was printed, s).
void showProgress(size_t done, size_t total, double elapsed, double& last_line) {
  const bool tty = ::isatty(STDERR_FILENO);
  const double eta = elapsed / done * (total - done);
  if (!tty) {
    if (done != 1 && done != total && elapsed - last_line < 10.0) return;
    last_line = elapsed;
    std::fprintf(stderr, "  %zu/%zu walks, %.0f s elapsed, ETA %.0f s\n", done, total, elapsed, eta);
    return;
  }
  const int width = 30, filled = static_cast<int>(width * done / total);
  std::fprintf(stderr, "\r  [%s%s] %zu/%zu walks, %.0f s elapsed, ETA %.0f s ", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total, elapsed, eta);
  if (done == total) std::fprintf(stderr, "\n");
}

}  // namespace

std::vector<int> runBatch(const std::vector<BatchJob>& jobs, int parallel, const std::string& log_dir, bool progress) {
  fs::create_directories(log_dir);
  std::vector<int> status(jobs.size(), -1);
  std::map<pid_t, size_t> running;
  size_t next = 0, done = 0;
  double last_line = -1e9;
  const auto start = std::chrono::steady_clock::now();
  while (done < jobs.size()) {
    // Interrupted: start nothing new; the running walks got the signal too and clean up.
    if (interruptRequested()) next = jobs.size();
    if (running.empty() && next == jobs.size()) break;
    while (next < jobs.size() && static_cast<int>(running.size()) < std::max(1, parallel)) {
      running[spawnWalk(jobs[next], (fs::path(log_dir) / (jobs[next].label + ".log")).string())] = next;
      ++next;
    }
    int raw = 0;
    const pid_t pid = ::waitpid(-1, &raw, 0);
    if (pid < 0 && errno == EINTR) continue;
    if (pid < 0) throw std::runtime_error("lost track of the walk processes");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    status[it->second] = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    running.erase(it);
    ++done;
    if (progress) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      showProgress(done, jobs.size(), elapsed, last_line);
    }
  }
  if (progress && done < jobs.size() && ::isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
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
