// GaitPlan, dynamic gait: the preview-control COM against its ZMP reference, for the dynamic
// preset (half period 0.5 s, 10 % double support, 16 steps) at step lengths 0.2..0.5 m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gait/gait_plan.hpp"

namespace armswing::gait {
namespace {

// Gravity of the cart-table model, m/s^2.
constexpr double kGravity_mps2 = 9.81;

// The dynamic preset at a given step length; standing and rest long enough for the preview
// (1.6 s) and for the COM to settle (time constant sqrt(0.9 / 9.81) ~ 0.3 s).
GaitParams dynamicPreset(double step_length_m) {
  GaitParams params;
  params.steps = 16;
  params.step_length = step_length_m;
  params.half_period = 0.5;
  params.double_support_ratio = 0.1;
  params.stand_time = 2.0;
  params.rest_time = 2.0;
  return params;
}

// Plan evaluated at t.
GaitSample at(const GaitPlan& plan, double t) {
  GaitSample sample;
  plan.sample(t, sample);
  return sample;
}

// ZMP of the planned COM by the cart-table model, W, m.
Eigen::Vector2d modelZmp(const GaitPlan& plan, const GaitSample& s) {
  return s.p_W_com - (plan.params().com_height / kGravity_mps2) * s.a_W_com;
}

class DynamicGait : public ::testing::TestWithParam<double> {};

TEST_P(DynamicGait, ZmpOfThePlannedComTracksTheReference) {
  const GaitPlan plan(dynamicPreset(GetParam()));
  const GaitParams& p = plan.params();
  double max_error = 0.0;
  double max_error_mid_swing = 0.0;
  double sum_error = 0.0;
  int n = 0;
  for (double t = p.stand_time; t <= plan.duration(); t += 0.001) {
    const GaitSample s = at(plan, t);
    const double error = (modelZmp(plan, s) - s.p_W_zmp).norm();
    max_error = std::max(max_error, error);
    sum_error += error;
    ++n;
    if (s.contacts.stanceFoot() == -1) continue;
    const Footstep& f = plan.footsteps()[static_cast<std::size_t>(s.step_index - 1)];
    if (t > f.t_liftoff + 0.05 && t < f.t_touchdown - 0.05) {
      max_error_mid_swing = std::max(max_error_mid_swing, error);
    }
  }
  // Away from the 50 ms double-support ramps the error is a few mm.
  EXPECT_LT(max_error_mid_swing, 0.006);
  EXPECT_LT(sum_error / n, 0.0035);
  // At the corners of the ramps (the ZMP jumps a step length in 50 ms) the jerk penalty
  // R = 1e-6 costs ~6 % of the step length: 14 mm at 0.2 m, 30 mm at 0.5 m.
  EXPECT_LT(max_error, 0.07 * p.step_length);
}

TEST_P(DynamicGait, ZmpStaysUnderTheStanceFootInSingleSupport) {
  const GaitPlan plan(dynamicPreset(GetParam()));
  for (double t = 0.0; t <= plan.duration(); t += 0.001) {
    const GaitSample s = at(plan, t);
    if (s.contacts.stanceFoot() == -1) continue;
    const Eigen::Vector3d& p_W_stance = s.contacts.stanceFoot() == 0 ? s.p_W_soleL : s.p_W_soleR;
    const Eigen::Vector2d offset = modelZmp(plan, s) - p_W_stance.head<2>();
    EXPECT_LT(std::abs(offset.x()), 0.1) << t;
    EXPECT_LT(std::abs(offset.y()), 0.05) << t;
    // The reference itself is the stance-foot centre.
    EXPECT_LT((s.p_W_zmp - p_W_stance.head<2>()).norm(), 1e-12) << t;
  }
}

TEST_P(DynamicGait, ComVelocityAndAccelerationMatchFiniteDifferences) {
  const GaitPlan plan(dynamicPreset(GetParam()));
  const double h = 1e-4;
  // Sample off the plan_dt grid and on it.
  for (double t = 0.0013; t < plan.duration() - h; t += 0.0371) {
    for (double t_s : {t, std::round(t / 0.005) * 0.005}) {
      const GaitSample minus = at(plan, t_s - h);
      const GaitSample mid = at(plan, t_s);
      const GaitSample plus = at(plan, t_s + h);
      const Eigen::Vector2d v_fd = (plus.p_W_com - minus.p_W_com) / (2 * h);
      const Eigen::Vector2d a_fd = (plus.v_W_com - minus.v_W_com) / (2 * h);
      const Eigen::Vector2d a_fd2 = (plus.p_W_com - 2 * mid.p_W_com + minus.p_W_com) / (h * h);
      EXPECT_LT((mid.v_W_com - v_fd).norm(), 1e-5) << t_s;
      EXPECT_LT((mid.a_W_com - a_fd).norm(), 1e-3) << t_s;
      EXPECT_LT((mid.a_W_com - a_fd2).norm(), 1e-2) << t_s;
    }
  }
}

TEST_P(DynamicGait, ComMovesForwardAndEndsAtRestOnTheFinalMidpoint) {
  const GaitPlan plan(dynamicPreset(GetParam()));
  const GaitParams& p = plan.params();
  double min_vx = 0.0;
  for (double t = 0.0; t <= plan.duration(); t += 0.002) {
    min_vx = std::min(min_vx, at(plan, t).v_W_com.x());
  }
  // Never walks backwards.
  EXPECT_GT(min_vx, -1e-4);
  const GaitSample end = at(plan, plan.duration());
  const Footstep& last = plan.footsteps().back();
  const Footstep& before_last = plan.footsteps()[plan.footsteps().size() - 2];
  const Eigen::Vector2d p_W_mid = 0.5 * (last.p_W_sole + before_last.p_W_sole).head<2>();
  EXPECT_LT((end.p_W_com - p_W_mid).norm(), 1e-3);
  EXPECT_LT(end.v_W_com.norm(), 1e-3);
  EXPECT_NEAR(end.p_W_com.x() - p.p_W_com0.x(), plan.plannedDistance(), 1e-3);
  EXPECT_NEAR(plan.plannedDistance(), (p.steps - 1) * p.step_length, 1e-12);
  // Beyond the end: held there, at rest.
  const GaitSample later = at(plan, plan.duration() + 3.0);
  EXPECT_EQ(later.p_W_com, end.p_W_com);
  EXPECT_EQ(later.v_W_com.norm(), 0.0);
  EXPECT_EQ(later.a_W_com.norm(), 0.0);
  EXPECT_EQ(later.step_index, p.steps + 1);
}

TEST_P(DynamicGait, ComStartsMovingOnlyWhenTheFirstStepEntersThePreview) {
  const GaitPlan plan(dynamicPreset(GetParam()));
  const GaitParams& p = plan.params();
  const double t_first_change = p.stand_time - p.preview_time;
  for (double t = -1.0; t <= t_first_change; t += 0.01) {
    const GaitSample s = at(plan, t);
    EXPECT_EQ(s.p_W_com, p.p_W_com0) << t;
    EXPECT_EQ(s.v_W_com.norm(), 0.0) << t;
  }
  // By the first double support it has already shifted towards the first stance foot (left).
  const GaitSample s = at(plan, p.stand_time);
  EXPECT_GT(s.p_W_com.y(), 0.01);
  EXPECT_GT(s.p_W_com.x(), 0.01);
  EXPECT_EQ(s.p_W_zmp, p.p_W_com0);
}

INSTANTIATE_TEST_SUITE_P(StepLengths, DynamicGait, ::testing::Values(0.2, 0.3, 0.4, 0.5));

TEST(DynamicGaitPlan, ShortStandingStartsMovingAtOnceFromRest) {
  GaitParams p = dynamicPreset(0.3);
  p.stand_time = 0.5;
  const GaitPlan plan(p);
  const GaitSample start = at(plan, 0.0);
  EXPECT_EQ(start.p_W_com, p.p_W_com0);
  EXPECT_EQ(start.v_W_com.norm(), 0.0);
  EXPECT_EQ(start.a_W_com.norm(), 0.0);
  EXPECT_NE(at(plan, 0.1).p_W_com, p.p_W_com0);
}

TEST(DynamicGaitPlan, OffsetStartKeepsTheGeometry) {
  GaitParams p = dynamicPreset(0.3);
  p.p_W_soleL0 = {1.0, 0.59, 0.0};
  p.p_W_soleR0 = {1.0, 0.41, 0.0};
  p.p_W_com0 = {1.0, 0.5};
  const GaitPlan plan(p);
  // At rest until the first step shows in the preview, and at rest on the final midpoint.
  EXPECT_EQ(at(plan, 0.3).p_W_com, p.p_W_com0);
  const GaitSample end = at(plan, plan.duration());
  EXPECT_LT((end.p_W_com - Eigen::Vector2d(1.0 + 15 * 0.3, 0.5)).norm(), 1e-3);
}

}  // namespace
}  // namespace armswing::gait
