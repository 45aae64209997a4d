#include "experiment/gait_events.hpp"

#include <algorithm>

namespace armswing::experiment {

GaitEventDetector::GaitEventDetector(double threshold_N) : threshold_N_(threshold_N) { events_.reserve(256); }

void GaitEventDetector::add(double time, int step, const std::array<double, 2>& f_z_N) {
  for (int f = 0; f < 2; ++f) {
    const bool above = f_z_N[f] >= threshold_N_;
    if (!crossing_[f]) {
      if (above == standing_[f]) continue;
      crossing_[f] = true;
      crossing_since_[f] = time;
      crossing_step_[f] = step;
    }
    // Decide kGaitEventHold_s after the first crossing: an event if the force is still on the
    // new side then (bounces in between do not matter), none if it is back.
    if (time - crossing_since_[f] + 1e-12 < kGaitEventHold_s) continue;
    crossing_[f] = false;
    if (above == standing_[f]) continue;
    standing_[f] = above;
    events_.push_back({crossing_since_[f], f, above, crossing_step_[f]});
  }
}

bool writeGaitEvents(const std::string& path, const std::vector<GaitEvent>& events) {
  std::vector<GaitEvent> sorted = events;
  std::stable_sort(sorted.begin(), sorted.end(), [](const GaitEvent& a, const GaitEvent& b) { return a.time < b.time; });
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fputs("time,foot,event,step\n", f);
  for (const GaitEvent& e : sorted) {
    std::fprintf(f, "%.3f,%s,%s,%d\n", e.time, e.foot == 0 ? "left" : "right", e.strike ? "heel_strike" : "toe_off",
                 e.step);
  }
  return std::fclose(f) == 0;
}

}  // namespace armswing::experiment
