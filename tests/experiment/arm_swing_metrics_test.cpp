// The steady-state measures set beside people's, from synthetic ticks (no walk): shoulder
// flexion's stride- and step-frequency amplitudes recover the sinusoids they are made of, its
// extent is the samples' smallest and largest value, and each foot's peak free moment counts only
// its steady-state stance (vertical force at least kStanceForceMin_N).
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/arm_swing_metrics.hpp"

namespace armswing::experiment {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// Ticks of 1 ms through an 8-step walk of 0.5 s steps (steady state: steps 3 … 6, 1.5 … 3.5 s),
// the left shoulder flexing A1 sin(2π t / 1 s) + A2 sin(2π t / 0.5 s) deg (a stride of 1 s) and
// the right one the opposite; `extra` edits each record before it is added.
template <class Edit>
ArmSwingMetrics walkOf(double a1_deg, double a2_deg, Edit extra) {
  ArmSwingAccumulator acc(8, 10);
  TickRecord r;
  for (long tick = 0; tick <= 4000; ++tick) {
    r.time = tick * 1e-3;
    r.step_index = static_cast<int>(std::floor(r.time / 0.5));
    const double deg = a1_deg * std::sin(2.0 * M_PI * r.time) + a2_deg * std::sin(4.0 * M_PI * r.time + 0.3);
    r.shoulder_flex = {deg * kDegToRad, -deg * kDegToRad};
    r.hip_flex = {-deg * kDegToRad, deg * kDegToRad};
    r.wrench_meas = {};
    extra(r);
    acc.add(r);
  }
  return acc.result("finished");
}

TEST(ArmSwingMetrics, StrideAndStepAmplitudesRecoverTheirSinusoids) {
  const ArmSwingMetrics m = walkOf(12.0, 3.0, [](TickRecord&) {});
  ASSERT_TRUE(m.steady_valid) << m.steady_invalid_reason;
  EXPECT_EQ(m.fourier_strides, 2);
  EXPECT_NEAR(m.stride_frequency_Hz, 1.0, 1e-9);
  for (int f = 0; f < 2; ++f) {
    EXPECT_NEAR(m.shoulder_stride_amp[f], 12.0, 1e-9) << f;
    EXPECT_NEAR(m.shoulder_step_amp[f], 3.0, 1e-9) << f;
    EXPECT_NEAR(m.shoulder_max[f] - m.shoulder_min[f], f == 0 ? m.shoulder_range_l : m.shoulder_range_r, 1e-12);
    EXPECT_LE(m.shoulder_max[f], 15.0);
    EXPECT_GE(m.shoulder_min[f], -15.0);
  }
  EXPECT_NEAR(m.corr_shoulder_l_hip_r, 1.0, 1e-12);

  // One swing per step only: the stride component vanishes.
  const ArmSwingMetrics step_only = walkOf(0.0, 5.0, [](TickRecord&) {});
  EXPECT_NEAR(step_only.shoulder_stride_amp[0], 0.0, 1e-9);
  EXPECT_NEAR(step_only.shoulder_step_amp[0], 5.0, 1e-9);
}

TEST(ArmSwingMetrics, PeakFreeMomentCountsEachFootsSteadyStance) {
  const ArmSwingMetrics m = walkOf(10.0, 0.0, [](TickRecord& r) {
    // Left: loaded through the steady state with a free moment of up to 4 N·m, and a 50 N·m spike
    // while nearly unloaded (10 N) and another before the steady state (step 1).
    r.wrench_meas[0].f_W.z() = 500.0;
    r.wrench_meas[0].m_z_free = 4.0 * std::sin(2.0 * M_PI * r.time);
    if (std::abs(r.time - 2.0) < 1e-9) r.wrench_meas[0].f_W.z() = 10.0, r.wrench_meas[0].m_z_free = 50.0;
    if (std::abs(r.time - 0.7) < 1e-9) r.wrench_meas[0].m_z_free = -60.0;
    // Right: stands only in step 4, with −2.5 N·m at most.
    if (r.step_index == 4) r.wrench_meas[1].f_W.z() = 300.0, r.wrench_meas[1].m_z_free = -2.5;
  });
  ASSERT_TRUE(m.steady_valid);
  EXPECT_NEAR(m.free_moment_peak[0], 4.0, 1e-6);
  EXPECT_NEAR(m.free_moment_peak[1], 2.5, 1e-12);

  // A foot that never stands in the steady state has no peak (NaN, null in JSON).
  const ArmSwingMetrics unloaded = walkOf(10.0, 0.0, [](TickRecord&) {});
  EXPECT_TRUE(std::isnan(unloaded.free_moment_peak[0]));
}

TEST(ArmSwingMetrics, NoSteadyStateLeavesTheNewMeasuresNaN) {
  ArmSwingAccumulator acc(8, 10);
  TickRecord r;
  for (long tick = 0; tick < 2000; ++tick) r.time = tick * 1e-3, r.step_index = tick / 500, acc.add(r);
  const ArmSwingMetrics m = acc.result("fell");
  ASSERT_FALSE(m.steady_valid);
  for (int f = 0; f < 2; ++f) {
    EXPECT_TRUE(std::isnan(m.shoulder_min[f]) && std::isnan(m.shoulder_max[f]));
    EXPECT_TRUE(std::isnan(m.shoulder_stride_amp[f]) && std::isnan(m.shoulder_step_amp[f]));
    EXPECT_TRUE(std::isnan(m.free_moment_peak[f]));
  }
  EXPECT_TRUE(std::isnan(m.stride_frequency_Hz));
  EXPECT_TRUE(std::isnan(m.momentum.cancellation));
}

}  // namespace
}  // namespace armswing::experiment
