// Progress of a batch of walks on stderr, with an ETA: one bar redrawn in place on a terminal,
// plain lines at the first and last walk and at most every 10 s between otherwise.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace armswing::experiment {

// Shows how many of a fixed number of walks are done.
class WalkProgress {
 public:
  // `total` walks; the clock starts now.
  explicit WalkProgress(std::size_t total);
  // Shows `done` walks of the total; `note` (e.g. "3 queued, 2 running") follows the ETA.
  void show(std::size_t done, const std::string& note = "");
  // Ends a bar left unfinished on a terminal with a line break.
  void finish(std::size_t done) const;
  // Seconds since construction.
  double elapsed() const;

 private:
  // Number of walks.
  std::size_t total_;
  // When the progress began.
  std::chrono::steady_clock::time_point start_;
  // Elapsed time of the last plain line, s.
  double last_line_ = -1e9;
  // Walks done at the last call (plain lines only repeat on change or every 10 s).
  std::size_t last_done_ = static_cast<std::size_t>(-1);
};

}  // namespace armswing::experiment
