#include "experiment/arm_swing_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace armswing::experiment {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Pearson correlation; 0 when either series is constant or empty.
double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = a.size();
  if (n < 2) return 0.0;
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) ma += a[i], mb += b[i];
  ma /= n, mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

// max − min of a series (0 when empty).
double range(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *hi - *lo;
}

// Angle difference wrapped to (−π, π].
double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

ArmSwingAccumulator::ArmSwingAccumulator(int steps, long sample_every)
    : first_step_(3), last_step_(steps - 2), sample_every_(std::max(1L, sample_every)) {
  for (auto* v : {&shoulder_l_, &shoulder_r_, &hip_l_, &hip_r_}) v->reserve(20000);
}

void ArmSwingAccumulator::add(const TickRecord& r) {
  const bool single = r.support != gait::Support::Double;
  const int stance = r.support == gait::Support::Left ? 0 : 1;

  // Yaw slip of the stance foot during each single support.
  if (single && last_support_ != r.support) yaw_start_ = r.yaw_foot[stance];
  if (single) yaw_now_ = r.yaw_foot[stance];
  if (last_support_ != gait::Support::Double && last_support_ != r.support) {
    const double slip = std::abs(wrap(yaw_now_ - yaw_start_)) * kRadToDeg;
    yaw_slip_max_ = std::max(yaw_slip_max_, slip);
    yaw_slip_total_ += slip;
  }
  last_support_ = r.support;

  const bool steady = r.step_index >= first_step_ && r.step_index <= last_step_;
  if (!steady) return;
  if (single) {
    const double mz = r.wrench_meas[stance].m_W_sole.z(), mz_pred = r.wrench_pred[stance][5];
    mz_sum2_ += mz * mz;
    mz_pred_sum2_ += mz_pred * mz_pred;
    mz_peak_ = std::max(mz_peak_, std::abs(mz));
    ++mz_count_;
  }
  if (tick_++ % sample_every_ == 0) {
    shoulder_l_.push_back(r.shoulder_flex[0] * kRadToDeg);
    shoulder_r_.push_back(r.shoulder_flex[1] * kRadToDeg);
    hip_l_.push_back(r.hip_flex[0] * kRadToDeg);
    hip_r_.push_back(r.hip_flex[1] * kRadToDeg);
  }
}

ArmSwingMetrics ArmSwingAccumulator::result() const {
  ArmSwingMetrics m;
  m.samples = static_cast<int>(shoulder_l_.size());
  m.shoulder_range_l = range(shoulder_l_);
  m.shoulder_range_r = range(shoulder_r_);
  m.corr_shoulders = correlation(shoulder_l_, shoulder_r_);
  m.corr_shoulder_l_hip_r = correlation(shoulder_l_, hip_r_);
  m.corr_shoulder_r_hip_l = correlation(shoulder_r_, hip_l_);
  m.moment_z_rms = mz_count_ ? std::sqrt(mz_sum2_ / mz_count_) : 0.0;
  m.moment_z_pred_rms = mz_count_ ? std::sqrt(mz_pred_sum2_ / mz_count_) : 0.0;
  m.moment_z_peak = mz_peak_;
  m.yaw_slip_max = yaw_slip_max_;
  m.yaw_slip_total = yaw_slip_total_;
  if (last_support_ != gait::Support::Double) {  // a walk that ended in single support
    const double slip = std::abs(wrap(yaw_now_ - yaw_start_)) * kRadToDeg;
    m.yaw_slip_max = std::max(m.yaw_slip_max, slip);
    m.yaw_slip_total += slip;
  }
  return m;
}

}  // namespace armswing::experiment
