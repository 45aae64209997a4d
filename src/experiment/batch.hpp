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

// Runs the jobs, `parallel` at a time, each child's output going to `log_dir/<label>.log`.
// Returns each job's exit status (0 finished, 1 fell or failed, 130 interrupted, −1 not started,
// other: error). After SIGINT/SIGTERM no new walk starts and the running ones finish cleaning up.
// `progress`: show progress with an ETA on stderr (a bar redrawn in place on a terminal, plain
// lines at most every 10 s otherwise).
std::vector<int> runBatch(const std::vector<BatchJob>& jobs, int parallel, const std::string& log_dir, bool progress);

// The summary.json of a run directory (throws std::runtime_error naming the file if unreadable).
nlohmann::json readSummary(const std::string& run_dir);

// Writes `text` to `path` through a temporary file and a rename (no half-written file).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace armswing::experiment
