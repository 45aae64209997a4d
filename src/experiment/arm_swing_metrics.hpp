// The paper's measures of a walk, over its steady state (steps 3 … N−2: the first two and the
// last two steps are excluded): arm swing (shoulder flexion ranges and correlations), the stance
// foot's measured vertical moment in single support, and stance-foot yaw slip.
#pragma once

#include <vector>

#include "experiment/walk_session.hpp"

namespace armswing::experiment {

// What the metrics say about one walk (degrees, N·m).
struct ArmSwingMetrics {
  // Samples (10 ms) in the steady state; 0 means the walk never reached it.
  int samples = 0;
  // Shoulder flexion range (max − min), deg, [left, right].
  double shoulder_range_l = 0.0, shoulder_range_r = 0.0;
  // Pearson correlation of left with right shoulder flexion.
  double corr_shoulders = 0.0;
  // Correlation of each arm's shoulder flexion with the opposite hip's flexion.
  double corr_shoulder_l_hip_r = 0.0, corr_shoulder_r_hip_l = 0.0;
  // Stance foot's measured vertical moment about its sole centre in single support: RMS and peak |·|.
  double moment_z_rms = 0.0, moment_z_peak = 0.0;
  // The controller's predicted stance moment in single support, RMS.
  double moment_z_pred_rms = 0.0;
  // Stance-foot yaw slip over the whole walk: the largest turn about W z of a stance foot during
  // one single support, and the sum over all single supports, deg.
  double yaw_slip_max = 0.0, yaw_slip_total = 0.0;
};

// Accumulates the metrics tick by tick.
class ArmSwingAccumulator {
 public:
  // `steps`: planned steps (steady state = steps 3 … steps − 2); `sample_every`: ticks per sample.
  ArmSwingAccumulator(int steps, long sample_every);
  // Adds one tick.
  void add(const TickRecord& r);
  // The metrics so far.
  ArmSwingMetrics result() const;

 private:
  int first_step_, last_step_;
  long sample_every_, tick_ = 0;
  std::vector<double> shoulder_l_, shoulder_r_, hip_l_, hip_r_;
  double mz_sum2_ = 0.0, mz_peak_ = 0.0, mz_pred_sum2_ = 0.0;
  long mz_count_ = 0;
  // Single-support bookkeeping for yaw slip: the support of the previous tick and the stance
  // foot's yaw at the start of the current single support (rad).
  gait::Support last_support_ = gait::Support::Double;
  double yaw_start_ = 0.0, yaw_slip_max_ = 0.0, yaw_slip_total_ = 0.0, yaw_now_ = 0.0;
};

}  // namespace armswing::experiment
