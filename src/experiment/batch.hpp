// Many walks at once: each is `armswing walk` run as a child process of this executable, so every
// run is exactly the run one would get alone (no shared state), and the machine's cores are used.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace armswing::experiment {

// One walk of a batch.
struct BatchJob {
  // Short name for progress and the log file.
  std::string label;
  // Arguments after `armswing walk` (--config, --set …); `--out out_dir` is appended.
  std::vector<std::string> args;
  // Run directory the walk writes.
  std::string out_dir;
};

// How one walk of a batch ended: its exit status (as runBatch returns it) and, where the backend
// knows more than the status (a cluster task that ended before the walk did), why.
struct WalkEnd {
  // Exit status; −1: not started or no status came back.
  int exit_status = -1;
  // Empty, or the reason the walk has no result.
  std::string reason;
};

// The exit status of a walk stopped at its time-out (as coreutils' `timeout` reports it).
constexpr int kTimedOutStatus = 124;

// Runs the jobs, `parallel` at a time, each child's output going to `log_dir/<label>.log`.
// Returns each job's exit status (0 finished, 1 fell or failed, kTimedOutStatus stopped after
// `timeout_s` s of wall time (SIGTERM, SIGKILL 10 s later; 0: no limit), 130 interrupted, −1 not
// started, other: error). After SIGINT/SIGTERM no new walk starts and the running ones finish
// cleaning up. `progress`: show progress with an ETA on stderr (WalkProgress).
std::vector<int> runBatch(const std::vector<BatchJob>& jobs, int parallel, const std::string& log_dir, bool progress,
                          double timeout_s = 0.0);

// The summary.json of a run directory (throws std::runtime_error naming the file if unreadable).
nlohmann::json readSummary(const std::string& run_dir);

// Writes `text` to `path` through a temporary file and a rename (no half-written file).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace armswing::experiment
