// GaitPlan: timeline, footsteps, swing trajectories, the static gait's COM and parameter validation.
#include "gait/gait_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace armswing::gait {
namespace {

// The static preset: slow steps with a long double support.
GaitParams staticPreset() {
  GaitParams params;
  params.steps = 8;
  params.step_length = 0.3;
  params.half_period = 2.0;
  params.double_support_ratio = 0.4;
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

// Start of step k's double support, s.
double stepStart(const GaitParams& p, int k) { return p.stand_time + (k - 1) * p.half_period; }

TEST(GaitPlan, DurationAndDistance) {
  const GaitParams p = staticPreset();
  const GaitPlan plan(p);
  EXPECT_DOUBLE_EQ(plan.duration(), 2.0 + 8 * 2.0 + 0.8 + 2.0);
  EXPECT_DOUBLE_EQ(plan.plannedDistance(), 7 * 0.3);
  EXPECT_EQ(plan.params().steps, 8);
  const GaitSample end = at(plan, plan.duration() + 5.0);
  // The preview-planned COM settles on the final midpoint during the rest.
  EXPECT_NEAR(end.p_W_com.x() - p.p_W_com0.x(), plan.plannedDistance(), 1e-3);
  EXPECT_NEAR(end.p_W_com.y(), 0.0, 1e-3);
}

TEST(GaitPlan, TimelineAlternatesSupportRightFootFirst) {
  const GaitParams p = staticPreset();
  const GaitPlan plan(p);
  const double ds = 0.8;
  EXPECT_EQ(at(plan, -1.0).contacts.stanceFoot(), -1);
  EXPECT_EQ(at(plan, -1.0).step_index, 0);
  EXPECT_EQ(at(plan, 0.5).contacts.stanceFoot(), -1);
  EXPECT_EQ(at(plan, 0.5).step_index, 0);
  for (int k = 1; k <= p.steps; ++k) {
    const double t0 = stepStart(p, k);
    const GaitSample ds_mid = at(plan, t0 + 0.5 * ds);
    EXPECT_EQ(ds_mid.contacts.stanceFoot(), -1) << k;
    EXPECT_EQ(ds_mid.step_index, k);
    const GaitSample ss_mid = at(plan, t0 + ds + 0.5 * (p.half_period - ds));
    // Right foot swings on odd steps, so the left foot is the stance foot.
    EXPECT_EQ(ss_mid.contacts.stanceFoot(), k % 2 == 1 ? 0 : 1) << k;
    EXPECT_EQ(ss_mid.step_index, k);
    EXPECT_EQ(plan.footsteps()[static_cast<std::size_t>(k - 1)].left, k % 2 == 0);
  }
  const double t_final = stepStart(p, p.steps + 1);
  EXPECT_EQ(at(plan, t_final + 0.1).contacts.stanceFoot(), -1);
  EXPECT_EQ(at(plan, t_final + 0.1).step_index, p.steps + 1);
  EXPECT_EQ(at(plan, plan.duration() - 0.01).step_index, p.steps + 1);
  EXPECT_EQ(at(plan, plan.duration() + 1.0).step_index, p.steps + 1);
  EXPECT_EQ(at(plan, plan.duration() + 1.0).contacts.stanceFoot(), -1);
}

TEST(GaitPlan, LeftFootFirstFlipsTheSequence) {
  GaitParams p = staticPreset();
  p.right_foot_first = false;
  const GaitPlan plan(p);
  for (int k = 1; k <= p.steps; ++k) {
    EXPECT_EQ(plan.footsteps()[static_cast<std::size_t>(k - 1)].left, k % 2 == 1);
    const Footstep& f = plan.footsteps()[static_cast<std::size_t>(k - 1)];
    const GaitSample ss_mid = at(plan, f.t_liftoff + 0.1);
    EXPECT_EQ(ss_mid.contacts.stanceFoot(), k % 2 == 1 ? 1 : 0);
  }
}

TEST(GaitPlan, FootstepPlacementAndClosingStep) {
  GaitParams p = staticPreset();
  // Off-nominal start: shifted, wider than step_width, feet at different heights.
  p.p_W_soleL0 = {0.10, 0.14, 0.02};
  p.p_W_soleR0 = {0.10, -0.10, 0.01};
  p.p_W_com0 = {0.12, 0.02};
  const GaitPlan plan(p);
  const auto& steps = plan.footsteps();
  ASSERT_EQ(steps.size(), 8u);
  const double x0 = 0.10;
  const double y_mid = 0.02;
  for (int k = 1; k <= p.steps; ++k) {
    const Footstep& f = steps[static_cast<std::size_t>(k - 1)];
    EXPECT_EQ(f.index, k);
    const double x_expected = x0 + (k < p.steps ? k : p.steps - 1) * p.step_length;
    EXPECT_NEAR(f.p_W_sole.x(), x_expected, 1e-12) << k;
    EXPECT_NEAR(f.p_W_sole.y(), y_mid + (f.left ? 0.5 : -0.5) * p.step_width, 1e-12) << k;
    EXPECT_DOUBLE_EQ(f.p_W_sole.z(), f.left ? 0.02 : 0.01);
    EXPECT_NEAR(f.t_liftoff, stepStart(p, k) + 0.8, 1e-12);
    EXPECT_NEAR(f.t_touchdown, stepStart(p, k) + 2.0, 1e-12);
  }
  // The closing step lands beside the stance foot.
  EXPECT_DOUBLE_EQ(steps.back().p_W_sole.x(), steps[steps.size() - 2].p_W_sole.x());
  // Final COM: midpoint of the final feet.
  EXPECT_NEAR(plan.plannedDistance(), x0 + 7 * 0.3 - 0.12, 1e-12);
  const GaitSample end = at(plan, plan.duration());
  EXPECT_NEAR(end.p_W_com.x(), x0 + 7 * 0.3, 1e-3);
  EXPECT_NEAR(end.p_W_com.y(), y_mid, 1e-3);
  EXPECT_TRUE(end.p_W_soleL.isApprox(Eigen::Vector3d(x0 + 2.1, y_mid + 0.09, 0.02)));
  EXPECT_TRUE(end.p_W_soleR.isApprox(Eigen::Vector3d(x0 + 2.1, y_mid - 0.09, 0.01)));
  // Standing: the initial feet.
  EXPECT_EQ(at(plan, 0.2).p_W_soleL, p.p_W_soleL0);
  EXPECT_EQ(at(plan, 0.2).p_W_soleR, p.p_W_soleR0);
}

TEST(GaitPlan, SwingTrajectoryIsContinuousAndPeaksAtMidSwing) {
  const GaitParams p = staticPreset();
  const GaitPlan plan(p);
  const double eps = 1e-7;
  Eigen::Vector3d p_W_prev_landing_L = p.p_W_soleL0;
  Eigen::Vector3d p_W_prev_landing_R = p.p_W_soleR0;
  for (const Footstep& f : plan.footsteps()) {
    Eigen::Vector3d& p_W_start = f.left ? p_W_prev_landing_L : p_W_prev_landing_R;
    const auto sole = [&](const GaitSample& s) { return f.left ? s.p_W_soleL : s.p_W_soleR; };
    const auto stance = [&](const GaitSample& s) { return f.left ? s.p_W_soleR : s.p_W_soleL; };
    // Liftoff: the sole is where it landed last, at rest, on both sides of the instant.
    const GaitSample before = at(plan, f.t_liftoff - eps);
    const GaitSample after = at(plan, f.t_liftoff + eps);
    EXPECT_LT((sole(before) - p_W_start).norm(), 1e-9);
    EXPECT_LT((sole(after) - p_W_start).norm(), 1e-9);
    EXPECT_LT(after.v_W_swing.norm(), 1e-6);
    // The sole leaves the floor straight up: only vertical acceleration, 32 h / ss².
    const double ss = f.t_touchdown - f.t_liftoff;
    EXPECT_LT(after.a_W_swing.head<2>().norm(), 1e-4);
    EXPECT_NEAR(after.a_W_swing.z(), 32.0 * p.swing_height / (ss * ss), 1e-3);
    // Touchdown: on the footstep, at rest.
    const GaitSample landing = at(plan, f.t_touchdown - eps);
    const GaitSample landed = at(plan, f.t_touchdown + eps);
    EXPECT_LT((sole(landing) - f.p_W_sole).norm(), 1e-9);
    EXPECT_LT((sole(landed) - f.p_W_sole).norm(), 1e-9);
    EXPECT_LT(landing.v_W_swing.norm(), 1e-6);
    EXPECT_EQ(landed.contacts.stanceFoot(), -1);
    // Mid swing: peak height above the start, horizontally half way.
    const GaitSample mid = at(plan, 0.5 * (f.t_liftoff + f.t_touchdown));
    EXPECT_NEAR(mid.p_W_swing.z(), p_W_start.z() + p.swing_height, 1e-12);
    EXPECT_NEAR(mid.v_W_swing.z(), 0.0, 1e-12);
    EXPECT_TRUE(mid.p_W_swing.head<2>().isApprox(0.5 * (p_W_start + f.p_W_sole).head<2>()));
    // Throughout the swing: above the start height, stance foot fixed, sole = swing reference.
    for (double t = f.t_liftoff; t <= f.t_touchdown; t += 0.01) {
      const GaitSample s = at(plan, t);
      EXPECT_GE(s.p_W_swing.z(), p_W_start.z() - 1e-12);
      EXPECT_LE(s.p_W_swing.z(), p_W_start.z() + p.swing_height + 1e-12);
      EXPECT_EQ(sole(s), s.p_W_swing);
      EXPECT_EQ(stance(s), stance(mid));
    }
    p_W_start = f.p_W_sole;
  }
}

TEST(GaitPlan, SwingVelocityAndAccelerationMatchFiniteDifferences) {
  GaitParams p = staticPreset();
  p.half_period = 0.5;
  p.double_support_ratio = 0.1;
  p.swing_height = 0.08;
  const GaitPlan plan(p);
  const double h = 1e-5;
  for (const Footstep& f : plan.footsteps()) {
    for (double tau = 0.05; tau < 0.96; tau += 0.05) {
      const double t = f.t_liftoff + tau * (f.t_touchdown - f.t_liftoff);
      const GaitSample minus = at(plan, t - h);
      const GaitSample mid = at(plan, t);
      const GaitSample plus = at(plan, t + h);
      const Eigen::Vector3d v_fd = (plus.p_W_swing - minus.p_W_swing) / (2 * h);
      const Eigen::Vector3d a_fd = (plus.v_W_swing - minus.v_W_swing) / (2 * h);
      EXPECT_LT((mid.v_W_swing - v_fd).norm(), 1e-6) << f.index << " " << tau;
      EXPECT_LT((mid.a_W_swing - a_fd).norm(), 1e-5) << f.index << " " << tau;
    }
  }
}

TEST(GaitPlan, StaticComComesToRestAboveTheStanceFoot) {
  const GaitParams p = staticPreset();
  const GaitPlan plan(p);
  for (const Footstep& f : plan.footsteps()) {
    // In the middle half of single support the COM is above the stance sole (a 0.26 × 0.10 m
    // foot, with a 1 cm margin) and moving slowly: the walk is statically stable there.
    const double ss = f.t_touchdown - f.t_liftoff;
    for (double t = f.t_liftoff + 0.25 * ss; t < f.t_touchdown - 0.25 * ss; t += 0.01) {
      const GaitSample s = at(plan, t);
      const Eigen::Vector3d& p_W_stance = f.left ? s.p_W_soleR : s.p_W_soleL;
      const Eigen::Vector2d d = s.p_W_com - p_W_stance.head<2>();
      EXPECT_LT(std::abs(d.x()), 0.12) << f.index << " t " << t;
      EXPECT_LT(std::abs(d.y()), 0.04) << f.index << " t " << t;
      EXPECT_LT(s.v_W_com.norm(), 0.1) << f.index << " t " << t;
      EXPECT_EQ(s.p_W_zmp, p_W_stance.head<2>());
    }
  }
  // Standing, before the preview sees the first step: at the initial COM.
  EXPECT_LT((at(plan, 0.2).p_W_com - p.p_W_com0).norm(), 1e-9);
}

TEST(GaitPlan, StaticComIsSmoothAndConsistent) {
  const GaitParams p = staticPreset();
  const GaitPlan plan(p);
  const double h = 1e-5;
  double max_jump = 0.0;
  Eigen::Vector2d p_W_prev = at(plan, 0.0).p_W_com;
  for (double t = 0.0; t < plan.duration(); t += 0.001) {
    const GaitSample minus = at(plan, t - h);
    const GaitSample mid = at(plan, t);
    const GaitSample plus = at(plan, t + h);
    EXPECT_LT((mid.v_W_com - (plus.p_W_com - minus.p_W_com) / (2 * h)).norm(), 1e-6) << t;
    EXPECT_LT((mid.a_W_com - (plus.v_W_com - minus.v_W_com) / (2 * h)).norm(), 1e-3) << t;
    max_jump = std::max(max_jump, (mid.p_W_com - p_W_prev).norm());
    p_W_prev = mid.p_W_com;
  }
  // 1 ms steps of a COM that moves about 0.35 m per step.
  EXPECT_LT(max_jump, 1e-3);
}

TEST(GaitPlan, HoldsTheFinalStateBeyondTheEnd) {
  const GaitParams p = staticPreset();
  const GaitPlan plan(p);
  const GaitSample end = at(plan, plan.duration());
  const GaitSample later = at(plan, plan.duration() + 100.0);
  EXPECT_EQ(later.p_W_com, end.p_W_com);
  EXPECT_EQ(later.v_W_com.norm(), 0.0);
  EXPECT_EQ(later.a_W_com.norm(), 0.0);
  EXPECT_EQ(later.p_W_soleL, end.p_W_soleL);
  EXPECT_EQ(later.p_W_soleR, end.p_W_soleR);
  EXPECT_EQ(later.v_W_swing.norm(), 0.0);
  // NaN time is treated as the start rather than crashing.
  const GaitSample nan = at(plan, std::nan(""));
  EXPECT_EQ(nan.step_index, 0);
}

// Expects GaitPlan(params) to throw std::invalid_argument whose message contains key.
void expectRejected(const GaitParams& params, const std::string& key) {
  try {
    GaitPlan plan(params);
    ADD_FAILURE() << "accepted bad " << key;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(GaitPlan, RejectsInvalidParametersNamingTheKey) {
  const GaitParams good = staticPreset();
  EXPECT_NO_THROW(GaitPlan{good});
  GaitParams p = good;
  p.steps = 1;
  expectRejected(p, "GaitParams::steps");
  try {
    GaitPlan plan(p);
  } catch (const std::invalid_argument& e) {
    // Names the value and the allowed range too.
    EXPECT_NE(std::string(e.what()).find("1"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(">= 2"), std::string::npos) << e.what();
  }
  p = good; p.step_length = -0.1; expectRejected(p, "GaitParams::step_length");
  p = good; p.step_length = std::nan(""); expectRejected(p, "GaitParams::step_length");
  p = good; p.step_width = 0.0; expectRejected(p, "GaitParams::step_width");
  p = good; p.half_period = 0.0; expectRejected(p, "GaitParams::half_period");
  p = good; p.double_support_ratio = 0.0; expectRejected(p, "GaitParams::double_support_ratio");
  p = good; p.double_support_ratio = 1.0; expectRejected(p, "GaitParams::double_support_ratio");
  p = good; p.swing_height = -0.01; expectRejected(p, "GaitParams::swing_height");
  p = good; p.com_height = 0.0; expectRejected(p, "GaitParams::com_height");
  p = good; p.plan_dt = 0.0; expectRejected(p, "GaitParams::plan_dt");
  p = good; p.stand_time = -1.0; expectRejected(p, "GaitParams::stand_time");
  p = good; p.rest_time = -1.0; expectRejected(p, "GaitParams::rest_time");
  p = good; p.preview_time = -1.0; expectRejected(p, "GaitParams::preview_time");
  p = good; p.plan_dt = 1e-7; expectRejected(p, "GaitParams::plan_dt");
  // Zero step length (walking in place) and zero swing height are allowed.
  p = good; p.step_length = 0.0; p.swing_height = 0.0;
  EXPECT_NO_THROW(GaitPlan{p});
}

}  // namespace
}  // namespace armswing::gait
