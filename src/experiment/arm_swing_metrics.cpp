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

// Amplitude of the component of x[begin, begin + n) with k cycles over those n samples:
// (2/n) |Σ_i x_i exp(−2πi·k·i/n)|.
double fourierAmplitude(const std::vector<double>& x, size_t begin, size_t n, int k) {
  double re = 0.0, im = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double phase = 2.0 * M_PI * k * static_cast<double>(i) / static_cast<double>(n);
    re += x[begin + i] * std::cos(phase);
    im -= x[begin + i] * std::sin(phase);
  }
  return 2.0 / static_cast<double>(n) * std::hypot(re, im);
}

// Angle difference wrapped to (−π, π].
double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

ArmSwingAccumulator::ArmSwingAccumulator(int steps, long sample_every)
    : first_step_(3), last_step_(steps - 2), sample_every_(std::max(1L, sample_every)) {
  for (auto* v : {&shoulder_l_, &shoulder_r_, &hip_l_, &hip_r_, &sample_time_}) v->reserve(20000);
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
  yaw_budget_.add(r, steady);
  if (!steady) return;
  if (single) {
    const double mz = r.momentZAtContact(stance), mz_pred = r.momentZAtContact(stance, true);
    mz_sum2_ += mz * mz;
    mz_pred_sum2_ += mz_pred * mz_pred;
    mz_peak_ = std::max(mz_peak_, std::abs(mz));
    ++mz_count_;
  }
  for (int f = 0; f < 2; ++f) {
    if (r.wrench_meas[f].f_W.z() < kStanceForceMin_N) continue;
    free_peak_[f] = std::max(free_peak_[f], std::abs(r.wrench_meas[f].m_z_free));
    mz_peak_all_ = std::max(mz_peak_all_, std::abs(r.momentZAtContact(f)));
    ++stance_ticks_[f];
  }
  if (tick_++ % sample_every_ == 0) {
    shoulder_l_.push_back(r.shoulder_flex[0] * kRadToDeg);
    shoulder_r_.push_back(r.shoulder_flex[1] * kRadToDeg);
    hip_l_.push_back(r.hip_flex[0] * kRadToDeg);
    hip_r_.push_back(r.hip_flex[1] * kRadToDeg);
    sample_step_.push_back(r.step_index);
    if (sample_time_.empty()) com_x_first_ = r.p_W_com.x();
    com_x_last_ = r.p_W_com.x();
    sample_time_.push_back(r.time);
    momentum_.add(r.h_z);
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
  if (m.steady_valid) {
    fillSteadyState(m);
    fillStrides(m);
    fillFourier(m);
  } else {
    const double nan = std::nan("");
    m.shoulder_range_l = m.shoulder_range_r = m.shoulder_stride_range_l = m.shoulder_stride_range_r = nan;
    m.shoulder_min.fill(nan), m.shoulder_max.fill(nan);
    m.corr_shoulders = m.corr_shoulder_l_hip_r = m.corr_shoulder_r_hip_l = nan;
    m.corr_shoulder_l_hip_l = m.corr_shoulder_r_hip_r = nan;
    m.moment_z_rms = m.moment_z_peak = m.moment_z_pred_rms = m.moment_z_peak_all_phases = nan;
    m.angle_min.fill(nan), m.angle_max.fill(nan), m.angle_range.fill(nan);
    m.shoulder_stride_amp.fill(nan), m.shoulder_step_amp.fill(nan);
    m.stride_frequency_Hz = nan;
    m.speed = m.cadence = nan;
    m.free_moment_peak.fill(nan);
    m.momentum = AngularMomentumTally().result();  // every figure NaN
    m.yaw_budget = YawBudgetTally().result();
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

void ArmSwingAccumulator::fillSteadyState(ArmSwingMetrics& m) const {
  const double nan = std::nan("");
  // Speed between the first and last sample; cadence: the steady steps over their duration (the
  // samples' span plus one sample interval).
  const size_t n = sample_time_.size();
  const double span = n > 1 ? sample_time_.back() - sample_time_.front() : 0.0;
  m.speed = span > 0 ? (com_x_last_ - com_x_first_) / span : nan;
  m.cadence = span > 0 ? 60.0 * (last_step_ - first_step_ + 1) / (span * n / (n - 1)) : nan;
  for (int k = 0; k < kBodyAngleCount; ++k) {
    const bool sampled = angle_min_[k] <= angle_max_[k];
    m.angle_min[k] = sampled ? angle_min_[k] : nan;
    m.angle_max[k] = sampled ? angle_max_[k] : nan;
    m.angle_range[k] = sampled ? angle_max_[k] - angle_min_[k] : nan;
  }
  const std::array<const std::vector<double>*, 2> shoulder = {&shoulder_l_, &shoulder_r_};
  for (int f = 0; f < 2; ++f) {
    const bool sampled = !shoulder[f]->empty();
    m.shoulder_min[f] = sampled ? *std::min_element(shoulder[f]->begin(), shoulder[f]->end()) : nan;
    m.shoulder_max[f] = sampled ? *std::max_element(shoulder[f]->begin(), shoulder[f]->end()) : nan;
    m.free_moment_peak[f] = stance_ticks_[f] ? free_peak_[f] : nan;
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
  m.moment_z_peak_all_phases = stance_ticks_[0] + stance_ticks_[1] ? mz_peak_all_ : nan;
  m.momentum = momentum_.result();
  m.yaw_budget = yaw_budget_.result();
}

void ArmSwingAccumulator::fillStrides(ArmSwingMetrics& m) const {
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
  const double nan = std::nan("");
  m.strides = static_cast<int>(stride_l.size());
  m.shoulder_stride_range_l = m.strides ? median(stride_l) : nan;
  m.shoulder_stride_range_r = m.strides ? median(stride_r) : nan;
}

void ArmSwingAccumulator::fillFourier(ArmSwingMetrics& m) const {
  const double nan = std::nan("");
  m.shoulder_stride_amp.fill(nan), m.shoulder_step_amp.fill(nan);
  m.stride_frequency_Hz = nan;
  // The window: the samples of steps first … first + 2K − 1 (the samples are in time order).
  const int K = (last_step_ - first_step_ + 1) / 2;
  const int window_last_step = first_step_ + 2 * K - 1;
  size_t begin = 0;
  while (begin < sample_step_.size() && sample_step_[begin] < first_step_) ++begin;
  size_t end = begin;
  while (end < sample_step_.size() && sample_step_[end] <= window_last_step) ++end;
  const size_t n = end - begin;
  // The step component (2K cycles) needs more than 4K samples to lie below the Nyquist frequency.
  if (K < 1 || n <= static_cast<size_t>(4 * K) || sample_step_[end - 1] != window_last_step) return;
  m.fourier_strides = K;
  const double dt = (sample_time_[end - 1] - sample_time_[begin]) / static_cast<double>(n - 1);
  m.stride_frequency_Hz = K / (static_cast<double>(n) * dt);
  const std::array<const std::vector<double>*, 2> shoulder = {&shoulder_l_, &shoulder_r_};
  for (int f = 0; f < 2; ++f) {
    m.shoulder_stride_amp[f] = fourierAmplitude(*shoulder[f], begin, n, K);
    m.shoulder_step_amp[f] = fourierAmplitude(*shoulder[f], begin, n, 2 * K);
  }
}

}  // namespace armswing::experiment
