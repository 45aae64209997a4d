// Gait events as a force plate sees them: each foot's heel strike (initial contact) and toe-off,
// from its measured vertical ground force crossing a threshold, for events.csv.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace armswing::experiment {

// One event.
struct GaitEvent {
  // Time of the first tick past the threshold, s.
  double time = 0.0;
  // 0 left, 1 right.
  int foot = 0;
  // True for a heel strike (the force rises above the threshold), false for a toe-off.
  bool strike = false;
  // The walk's step index at that tick.
  int step = 0;
};

// Finds the events tick by tick. A crossing counts, at the time of its first tick, when the force
// is on its new side kGaitEventHold_s later, so that a bouncing landing is one strike and a
// shorter unloading is none.
class GaitEventDetector {
 public:
  // `threshold_N`: the vertical force that counts as standing (a force plate's 20 N).
  explicit GaitEventDetector(double threshold_N);
  // Adds one tick: time (s), step index, each foot's measured vertical force [left, right] (N).
  void add(double time, int step, const std::array<double, 2>& f_z_N);
  // The events so far, in time order.
  const std::vector<GaitEvent>& events() const { return events_; }

 private:
  // The standing threshold, N.
  double threshold_N_;
  // Per foot: whether it stands (the accepted state), whether the force is now on the other side,
  // and since when (s) with the step index then.
  std::array<bool, 2> standing_{true, true}, crossing_{false, false};
  std::array<double, 2> crossing_since_{0.0, 0.0};
  std::array<int, 2> crossing_step_{0, 0};
  // The events found.
  std::vector<GaitEvent> events_;
};

// Seconds after a crossing at which it is decided.
inline constexpr double kGaitEventHold_s = 0.02;

// Writes events.csv: a header `time,foot,event,step`, then one line per event (foot left|right,
// event heel_strike|toe_off). Returns false when the file cannot be written.
bool writeGaitEvents(const std::string& path, const std::vector<GaitEvent>& events);

}  // namespace armswing::experiment
