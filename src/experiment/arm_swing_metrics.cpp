#include "experiment/arm_swing_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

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

// Median of a non-empty series.
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Angle difference wrapped to (−π, π].
double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

ArmSwingAccumulator::ArmSwingAccumulator(int steps, long sample_every)
    : first_step_(3), last_step_(steps - 2), sample_every_(std::max(1L, sample_every)) {
  for (auto* v : {&shoulder_l_, &shoulder_r_, &hip_l_, &hip_r_}) v->reserve(20000);
  sample_step_.reserve(20000);
  angle_min_.fill(std::numeric_limits<double>::infinity());
  angle_max_.fill(-std::numeric_limits<double>::infinity());
}

void ArmSwingAccumulator::add(const TickRecord& r) {
  const int stance = r.contacts.stanceFoot();
  const bool single = stance >= 0;

  // Yaw slip of the stance foot during each single support.
  if (single && last_stance_ != stance) yaw_start_ = r.yaw_foot[stance];
  if (single) yaw_now_ = r.yaw_foot[stance];
  if (last_stance_ >= 0 && last_stance_ != stance) {
    const double slip = std::abs(wrap(yaw_now_ - yaw_start_)) * kRadToDeg;
    yaw_slip_max_ = std::max(yaw_slip_max_, slip);
    yaw_slip_total_ += slip;
  }
  last_stance_ = stance;
  last_time_ = r.time;
  last_step_seen_ = r.step_index;
  if (r.step_index > last_step_) passed_steady_state_ = true;

  const bool steady = r.step_index >= first_step_ && r.step_index <= last_step_;
  if (!steady) return;
  if (single) {
    const double mz = r.wrench_meas[stance].m_W_sole.z(), mz_pred = r.wrench_pred[stance][wbc::kWrenchRowMomentZ];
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
    sample_step_.push_back(r.step_index);
    for (int k = 0; k < kBodyAngleCount; ++k) {
      angle_min_[k] = std::min(angle_min_[k], r.angles[k] * kRadToDeg);
      angle_max_[k] = std::max(angle_max_[k], r.angles[k] * kRadToDeg);
    }
  }
}

ArmSwingMetrics ArmSwingAccumulator::result(const std::string& ending) const {
  ArmSwingMetrics m;
  m.samples = static_cast<int>(shoulder_l_.size());
  char why[300] = "";
  if (last_step_ < first_step_) {
    std::snprintf(why, sizeof why, "a walk of %d steps has no steady state (steps %d … N−2 need N >= %d)",
                  last_step_ + 2, first_step_, first_step_ + 2);
  } else if (!passed_steady_state_) {
    std::snprintf(why, sizeof why, "the walk ended at t = %.3f s in step %d, before its steady state (steps %d … %d) was over: %s",
                  last_time_, last_step_seen_, first_step_, last_step_, ending.c_str());
  }
  m.steady_valid = why[0] == '\0';
  m.steady_invalid_reason = why;
  const double nan = std::nan("");
  if (!m.steady_valid) {
    m.shoulder_range_l = m.shoulder_range_r = m.shoulder_stride_range_l = m.shoulder_stride_range_r = nan;
    m.corr_shoulders = m.corr_shoulder_l_hip_r = m.corr_shoulder_r_hip_l = nan;
    m.corr_shoulder_l_hip_l = m.corr_shoulder_r_hip_r = nan;
    m.moment_z_rms = m.moment_z_peak = m.moment_z_pred_rms = nan;
    m.angle_min.fill(nan), m.angle_max.fill(nan), m.angle_range.fill(nan);
  } else {
    for (int k = 0; k < kBodyAngleCount; ++k) {
      const bool sampled = angle_min_[k] <= angle_max_[k];
      m.angle_min[k] = sampled ? angle_min_[k] : nan;
      m.angle_max[k] = sampled ? angle_max_[k] : nan;
      m.angle_range[k] = sampled ? angle_max_[k] - angle_min_[k] : nan;
    }
    m.shoulder_range_l = range(shoulder_l_);
    m.shoulder_range_r = range(shoulder_r_);
    m.corr_shoulders = correlation(shoulder_l_, shoulder_r_);
    m.corr_shoulder_l_hip_r = correlation(shoulder_l_, hip_r_);
    m.corr_shoulder_r_hip_l = correlation(shoulder_r_, hip_l_);
    m.corr_shoulder_l_hip_l = correlation(shoulder_l_, hip_l_);
    m.corr_shoulder_r_hip_r = correlation(shoulder_r_, hip_r_);
    m.moment_z_rms = mz_count_ ? std::sqrt(mz_sum2_ / mz_count_) : nan;
    m.moment_z_pred_rms = mz_count_ ? std::sqrt(mz_pred_sum2_ / mz_count_) : nan;
    m.moment_z_peak = mz_count_ ? mz_peak_ : nan;
    // Per stride: steps (3, 4), (5, 6), … while both lie inside the steady state.
    std::vector<double> stride_l, stride_r;
    for (int first = first_step_; first + 1 <= last_step_; first += 2) {
      std::vector<double> l, r;
      for (size_t i = 0; i < sample_step_.size(); ++i) {
        if (sample_step_[i] == first || sample_step_[i] == first + 1) l.push_back(shoulder_l_[i]), r.push_back(shoulder_r_[i]);
      }
      if (l.empty()) continue;
      stride_l.push_back(range(l));
      stride_r.push_back(range(r));
    }
    m.strides = static_cast<int>(stride_l.size());
    m.shoulder_stride_range_l = m.strides ? median(stride_l) : nan;
    m.shoulder_stride_range_r = m.strides ? median(stride_r) : nan;
  }
  m.yaw_slip_max = yaw_slip_max_;
  m.yaw_slip_total = yaw_slip_total_;
  if (last_stance_ >= 0) {  // a walk that ended in single support
    const double slip = std::abs(wrap(yaw_now_ - yaw_start_)) * kRadToDeg;
    m.yaw_slip_max = std::max(m.yaw_slip_max, slip);
    m.yaw_slip_total += slip;
  }
  return m;
}

}  // namespace armswing::experiment
