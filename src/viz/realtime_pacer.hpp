// Real-time pacing of a simulation from a render loop: how many fixed timesteps each frame owes
// for the wall-clock time that passed × the playback speed, with the catch-up per frame capped
// so a stall (planning, a slow frame) never turns into a burst of simulation.
#pragma once

#include <algorithm>
#include <cmath>

namespace armswing::viz {

// Owed simulation time, in ticks of a fixed timestep.
class RealTimePacer {
 public:
  // `timestep_s`: one tick, s of simulation; `max_frame_s`: the most wall-clock time one frame
  // may catch up, s.
  explicit RealTimePacer(double timestep_s, double max_frame_s = 0.1) : timestep_s_(timestep_s), max_frame_s_(max_frame_s) {}

  // Ticks due after `wall_dt_s` seconds of wall clock at `speed` (simulation s per wall s; 0 = paused).
  int ticksDue(double wall_dt_s, double speed) {
    owed_s_ += std::clamp(wall_dt_s, 0.0, max_frame_s_) * speed;
    return static_cast<int>(std::floor(owed_s_ / timestep_s_ + 1e-9));
  }
  // Books the ticks actually run; when fewer than due ran (compute budget spent, or stopped
  // early on purpose) the rest is forgiven rather than owed, so the walk slows down instead of
  // falling ever further behind.
  void ran(int ticks_due, int ticks_run) {
    owed_s_ = ticks_run < ticks_due ? 0.0 : std::max(0.0, owed_s_ - ticks_run * timestep_s_);
  }
  // Nothing owed (a new walk, or resuming from a pause).
  void reset() { owed_s_ = 0.0; }

 private:
  double timestep_s_, max_frame_s_, owed_s_ = 0.0;
};

}  // namespace armswing::viz
