#include "gait/speed_relation.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace armswing::gait {

namespace {

// Grieve 1968 (as tabulated in later work): speed, m/s, and stride time, s.
constexpr std::array<double, 5> kSpeed_mps{0.8, 1.0, 1.33, 1.45, 1.6};
constexpr std::array<double, 5> kStrideTime_s{1.39, 1.22, 1.04, 0.99, 0.93};

// Stride time at speed v on the table's bodies: piecewise linear, the end segments extended.
double tableStrideTime(double v) noexcept {
  std::size_t i = 0;
  while (i + 2 < kSpeed_mps.size() && v > kSpeed_mps[i + 1]) ++i;
  const double s = (v - kSpeed_mps[i]) / (kSpeed_mps[i + 1] - kSpeed_mps[i]);
  return kStrideTime_s[i] + s * (kStrideTime_s[i + 1] - kStrideTime_s[i]);
}

}  // namespace

double strideTimeForSpeed(double speed_mps, double height_m) noexcept {
  const double scale = std::sqrt(height_m / kStrideTableHeight_m);
  return scale * tableStrideTime(speed_mps / scale);
}

}  // namespace armswing::gait
