// ZmpPreview: gains, step response, rest at an offset start, padding, the recursive preview sum and
// argument checks.
#include "gait/zmp_preview.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace armswing::gait {
namespace {

// COM height and control period of the usual setting, m and s.
constexpr double kComHeight_m = 0.9;
// Standard gravity, m/s².
constexpr double kGravity_mps2 = 9.81;
constexpr double kDt_s = 0.005;
// 1.6 s of preview at 5 ms.
constexpr int kPreviewSamples = 320;

// ZMP of a cart-table state [x, xd, xdd], m.
double zmpOf(const ZmpPreview& preview, const Eigen::Vector3d& state) {
  return (preview.C() * state)(0);
}

TEST(ZmpPreview, GainsAreFiniteAndThePreviewGainsDecay) {
  const ZmpPreview preview(kComHeight_m, kGravity_mps2, kDt_s, kPreviewSamples);
  EXPECT_GT(preview.riccatiIterations(), 0);
  EXPECT_GT(preview.integralGain(), 0.0);
  EXPECT_TRUE(preview.stateGain().allFinite());
  const std::vector<double>& g_d = preview.previewGains();
  ASSERT_EQ(g_d.size(), static_cast<std::size_t>(kPreviewSamples));
  EXPECT_DOUBLE_EQ(g_d.front(), -preview.integralGain());
  double peak = 0.0;
  for (double g : g_d) peak = std::max(peak, std::abs(g));
  // The gains decay with the pendulum time constant sqrt(zc/g) ~ 0.3 s: ~1 % left after 1.6 s.
  EXPECT_LT(std::abs(g_d.back()), 0.02 * peak);
  // Nearly all the steady-state weight is inside the horizon: Gx(0) + sum(Gd) ~ 0.
  double sum = 0.0;
  for (double g : g_d) sum += g;
  EXPECT_LT(std::abs(preview.stateGain()(0) + sum), 0.01 * preview.stateGain()(0));
}

TEST(ZmpPreview, StepResponseAnticipatesAndSettles) {
  const ZmpPreview preview(kComHeight_m, kGravity_mps2, kDt_s, kPreviewSamples);
  const int n = 2000;
  const int k_step = 1000;
  std::vector<double> ref_m(n, 0.0);
  for (int k = k_step; k < n; ++k) ref_m[static_cast<std::size_t>(k)] = 0.1;
  const std::vector<Eigen::Vector3d> states = preview.run(0.0, ref_m, n);
  ASSERT_EQ(states.size(), static_cast<std::size_t>(n));
  // At rest until the step enters the preview window, then moving before the step.
  EXPECT_EQ(states[static_cast<std::size_t>(k_step - kPreviewSamples)].norm(), 0.0);
  EXPECT_GT(states[static_cast<std::size_t>(k_step)](0), 0.01);
  // The ZMP tracks the step within 0.1 mm half a second after it; the COM ends at rest on it.
  for (int k = k_step + 100; k < n; ++k) {
    EXPECT_NEAR(zmpOf(preview, states[static_cast<std::size_t>(k)]), 0.1, 1e-4) << k;
  }
  EXPECT_NEAR(states.back()(0), 0.1, 1e-5);
  EXPECT_NEAR(states.back()(1), 0.0, 1e-5);
}

TEST(ZmpPreview, StaysAtRestAtAnOffsetStart) {
  const ZmpPreview preview(kComHeight_m, kGravity_mps2, kDt_s, kPreviewSamples);
  const std::vector<double> ref_m(100, 3.0);
  const std::vector<Eigen::Vector3d> states = preview.run(3.0, ref_m, 500);
  for (const Eigen::Vector3d& state : states) {
    EXPECT_DOUBLE_EQ(state(0), 3.0);
    EXPECT_DOUBLE_EQ(state(1), 0.0);
    EXPECT_DOUBLE_EQ(state(2), 0.0);
  }
}

TEST(ZmpPreview, ShortReferenceIsPaddedWithItsLastValue) {
  const ZmpPreview preview(kComHeight_m, kGravity_mps2, kDt_s, kPreviewSamples);
  std::vector<double> short_ref_m(400, 0.0);
  std::vector<double> long_ref_m(400 + 2000 + kPreviewSamples, 0.2);
  for (int k = 0; k < 400; ++k) long_ref_m[static_cast<std::size_t>(k)] = 0.0;
  short_ref_m.back() = 0.2;
  long_ref_m[399] = 0.2;
  const auto a = preview.run(0.0, short_ref_m, 2400);
  const auto b = preview.run(0.0, long_ref_m, 2400);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << k;
  EXPECT_NEAR(a.back()(0), 0.2, 1e-5);
}

// The recursive preview sum against the gains' direct sum Σ_j Gd(j) ref(k+j), on a walk-like
// reference (steps of 0.3 m with a sway), for preview horizons of 0, 1, 2 and 320 samples.
TEST(ZmpPreview, RecursivePreviewSumEqualsTheDirectSum) {
  for (int horizon : {0, 1, 2, kPreviewSamples}) {
    const ZmpPreview preview(kComHeight_m, kGravity_mps2, kDt_s, horizon);
    const int n = 1500;
    std::vector<double> ref_m(static_cast<std::size_t>(n + horizon));
    for (std::size_t k = 0; k < ref_m.size(); ++k)
      ref_m[k] = 0.3 * std::floor(static_cast<double>(k) / 100.0) + 0.05 * std::sin(0.03 * static_cast<double>(k));
    const std::vector<double> sums = preview.previewSums(ref_m, n);
    ASSERT_EQ(sums.size(), static_cast<std::size_t>(n));
    const std::vector<double>& g_d = preview.previewGains();
    double largest = 0.0;
    for (int k = 0; k < n; ++k) {
      double direct = 0.0;
      for (int j = 0; j < horizon; ++j) {
        direct += g_d[static_cast<std::size_t>(j)] * ref_m[static_cast<std::size_t>(k + 1 + j)];
      }
      largest = std::max(largest, std::abs(direct));
      EXPECT_NEAR(sums[static_cast<std::size_t>(k)], direct, 1e-9 * (1.0 + std::abs(direct))) << "horizon " << horizon << ", k " << k;
    }
    if (horizon > 0) {
      EXPECT_GT(largest, 1.0) << "a sum that vanishes would test nothing";
    }
  }
  const ZmpPreview preview(kComHeight_m, kGravity_mps2, kDt_s, kPreviewSamples);
  EXPECT_THROW(preview.previewSums(std::vector<double>(10 + kPreviewSamples - 1, 0.0), 10), std::invalid_argument);
}

TEST(ZmpPreview, RejectsBadArguments) {
  EXPECT_THROW(ZmpPreview(0.0, kGravity_mps2, kDt_s, 10), std::invalid_argument);
  EXPECT_THROW(ZmpPreview(kComHeight_m, kGravity_mps2, 0.0, 10), std::invalid_argument);
  EXPECT_THROW(ZmpPreview(kComHeight_m, 0.0, kDt_s, 10), std::invalid_argument);
  EXPECT_THROW(ZmpPreview(kComHeight_m, kGravity_mps2, kDt_s, -1), std::invalid_argument);
  EXPECT_THROW(ZmpPreview(kComHeight_m, kGravity_mps2, kDt_s, 10, 1.0, 0.0), std::invalid_argument);
  EXPECT_NO_THROW(ZmpPreview(kComHeight_m, kGravity_mps2, kDt_s, 0));
}

}  // namespace
}  // namespace armswing::gait
