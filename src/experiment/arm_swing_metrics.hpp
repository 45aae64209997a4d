// The paper's measures of a walk, over its steady state (steps 3 … N−2: the first two and the
// last two steps are excluded): arm swing (shoulder flexion ranges and correlations), the stance
// foot's measured vertical moment in single support, stance-foot yaw slip, and the steady-state
// extent of the other logged joint angles (body_angles.hpp). And the measures set beside people's
// (human_compare.hpp): shoulder flexion's stride- and step-frequency amplitudes, each foot's peak
// free moment over its stance, the vertical angular-momentum budget (angular_momentum.hpp) and
// where its rate comes from (yaw_budget.hpp).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "experiment/angular_momentum.hpp"
#include "experiment/yaw_budget.hpp"
#include "experiment/walk_session.hpp"

namespace armswing::experiment {

// What the metrics say about one walk (degrees, N·m). The steady-state measures are NaN (null in
// JSON) unless `steady_valid`.
struct ArmSwingMetrics {
  // True when the walk went through its whole steady state; else `steady_invalid_reason` says why.
  bool steady_valid = false;
  std::string steady_invalid_reason;
  // Samples (10 ms) in the steady state.
  int samples = 0;
  // Mean forward speed of the COM over the steady state (its x travel over the time between the
  // first and last sample), m/s; cadence, steady-state steps per minute.
  double speed = 0.0, cadence = 0.0;
  // Shoulder flexion range (max − min over the whole steady state), deg, [left, right]; the
  // paper's claims use this one.
  double shoulder_range_l = 0.0, shoulder_range_r = 0.0;
  // Shoulder flexion's smallest and largest steady-state sample, deg, [left, right] (the range's ends).
  std::array<double, 2> shoulder_min{}, shoulder_max{};
  // Shoulder flexion's amplitude at the stride frequency and at twice it (the step frequency), deg,
  // [left, right]: one swing per stride puts it at the first, one per step at the second. Over
  // whole strides: the window is steps 3 … 3 + 2K − 1, K = `fourier_strides` as many whole strides
  // (two steps) as the steady state holds; its n samples x_i (10 ms apart) span K stride periods,
  // and the amplitude at k cycles per window is A_k = (2/n) |Σ_i x_i exp(−2πi·k·i/n)| (a sinusoid
  // of amplitude A gives A; the mean does not enter). Stride: k = K; step: k = 2K.
  std::array<double, 2> shoulder_stride_amp{}, shoulder_step_amp{};
  int fourier_strides = 0;
  // The window's stride frequency K / (n Δt), Hz.
  double stride_frequency_Hz = 0.0;
  // Each foot's peak |free moment about its centre of pressure| (sim::FootWrench::m_z_free) over the
  // steady-state ticks it stands on, single and double support alike (measured vertical force of
  // at least kStanceForceMin_N, a force plate's threshold), N·m, [left, right].
  std::array<double, 2> free_moment_peak{};
  // The vertical angular-momentum budget over the steady-state samples.
  AngularMomentumBudget momentum;
  // Where that momentum's rate comes from over the steady-state ticks (yaw_budget.hpp).
  YawBudgetBySupport yaw_budget{};
  // Shoulder flexion range per stride (two steps, from step 3 on, whole strides inside the steady
  // state): the median over strides, deg, [left, right], and the number of strides.
  double shoulder_stride_range_l = 0.0, shoulder_stride_range_r = 0.0;
  int strides = 0;
  // Pearson correlation of left with right shoulder flexion.
  double corr_shoulders = 0.0;
  // Correlation of each arm's shoulder flexion with the opposite hip's flexion.
  double corr_shoulder_l_hip_r = 0.0, corr_shoulder_r_hip_l = 0.0;
  // Correlation of each arm's shoulder flexion with the same-side hip's flexion (arms.task=anti_normal
  // asks for it to be positive).
  double corr_shoulder_l_hip_l = 0.0, corr_shoulder_r_hip_r = 0.0;
  // Stance foot's measured vertical moment in single support, about the site of its contact (the
  // sole centre on a flat sole, the edge's middle on a heel or toe: where the foot-moment
  // condition holds it, TickRecord::d_W_contact_site): RMS and peak |·|.
  double moment_z_rms = 0.0, moment_z_peak = 0.0;
  // The controller's predicted stance moment in single support, RMS.
  double moment_z_pred_rms = 0.0;
  // Peak |measured vertical moment about its contact's site| of either foot over the steady-state
  // ticks it stands on (vertical force ≥ kStanceForceMin_N), single and double support alike:
  // the transfers' moments included (control.foot_moment_phases), N·m.
  double moment_z_peak_all_phases = 0.0;
  // Stance-foot yaw slip over the whole walk: the largest turn about W z of a stance foot during
  // one single support, and the sum over all single supports, deg.
  double yaw_slip_max = 0.0, yaw_slip_total = 0.0;
  // Each body angle's (body_angles.hpp) smallest and largest value and its range (max − min) over
  // the steady-state samples the shoulder flexion range uses, deg, indexed by BodyAngle.
  BodyAngles angle_min{}, angle_max{}, angle_range{};
};

// Vertical ground force above which a foot counts as standing for its peak free moment, N.
inline constexpr double kStanceForceMin_N = 20.0;

// Accumulates the metrics tick by tick.
class ArmSwingAccumulator {
 public:
  // `steps`: planned steps (steady state = steps 3 … steps − 2); `sample_every`: ticks per sample.
  ArmSwingAccumulator(int steps, long sample_every);
  // Adds one tick.
  void add(const TickRecord& r);
  // The metrics so far. `ending`: how the walk ended (status and reason), quoted as the reason
  // when it did not go through its whole steady state.
  ArmSwingMetrics result(const std::string& ending) const;

 private:
  // The steady-state extents, correlations, moments and momentum budget of a valid steady state.
  void fillSteadyState(ArmSwingMetrics& m) const;
  // The per-stride shoulder flexion ranges.
  void fillStrides(ArmSwingMetrics& m) const;
  // Shoulder flexion's stride- and step-frequency amplitudes (NaN when the window has no whole stride).
  void fillFourier(ArmSwingMetrics& m) const;

  int first_step_, last_step_;
  long sample_every_, tick_ = 0;
  std::vector<double> shoulder_l_, shoulder_r_, hip_l_, hip_r_;
  // Time of each sample, s.
  std::vector<double> sample_time_;
  // COM x of the first and the latest sample, W, m.
  double com_x_first_ = 0.0, com_x_last_ = 0.0;
  // Step index of each sample.
  std::vector<int> sample_step_;
  // True once a tick after the steady state's last step was seen.
  bool passed_steady_state_ = false;
  // Time (s) and step index of the last tick added.
  double last_time_ = 0.0;
  int last_step_seen_ = 0;
  double mz_sum2_ = 0.0, mz_peak_ = 0.0, mz_pred_sum2_ = 0.0, mz_peak_all_ = 0.0;
  long mz_count_ = 0;
  // Peak |free moment| per foot over its steady-state stance, N·m, and the ticks it stood.
  std::array<double, 2> free_peak_{0.0, 0.0};
  std::array<long, 2> stance_ticks_{0, 0};
  // The angular-momentum budget of the steady-state samples, and its rate's sources by tick.
  AngularMomentumTally momentum_;
  YawBudgetTally yaw_budget_;
  // Smallest and largest steady-state sample of each body angle, deg (±∞ before the first).
  BodyAngles angle_min_, angle_max_;
  // Single-support bookkeeping for yaw slip: the stance foot of the previous tick (0 left,
  // 1 right; −1 double support) and the stance foot's yaw at the start of the current single
  // support (rad).
  int last_stance_ = -1;
  double yaw_start_ = 0.0, yaw_slip_max_ = 0.0, yaw_slip_total_ = 0.0, yaw_now_ = 0.0;
};

}  // namespace armswing::experiment
