#include "experiment/walk_progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace armswing::experiment {

WalkProgress::WalkProgress(std::size_t total) : total_(total), start_(std::chrono::steady_clock::now()) {}

double WalkProgress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void WalkProgress::show(std::size_t done, const std::string& note) {
  const double t = elapsed();
  const long eta_s = done == 0 ? -1 : static_cast<long>(t / done * (total_ - done) + 0.5);
  const std::string eta = eta_s < 0 ? std::string("ETA ?") : "ETA " + std::to_string(eta_s) + " s";
  const std::string tail = note.empty() ? "" : ", " + note;
  if (!::isatty(STDERR_FILENO)) {
    const bool edge = done != last_done_ && (done == 1 || done == total_);
    if (!edge && t - last_line_ < 10.0) return;
    last_line_ = t;
    last_done_ = done;
    std::fprintf(stderr, "  %zu/%zu walks, %.0f s elapsed, %s%s\n", done, total_, t, eta.c_str(), tail.c_str());
    return;
  }
  if (done == total_ && last_done_ == total_) return;
  const int width = 30, filled = total_ == 0 ? width : static_cast<int>(width * done / total_);
  std::fprintf(stderr, "\r  [%s%s] %zu/%zu walks, %.0f s elapsed, %s%s  ", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total_, t, eta.c_str(), tail.c_str());
  if (done == total_) std::fprintf(stderr, "\n");
  last_done_ = done;
}

void WalkProgress::finish(std::size_t done) const {
  if (done < total_ && ::isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
}

}  // namespace armswing::experiment
