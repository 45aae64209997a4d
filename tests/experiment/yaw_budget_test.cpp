// The yaw budget's tally: each tick's terms are the feet's free moments and their horizontal
// forces' lever about the COM; the momentum's change over a step is paired with the wrenches of
// the tick it starts from; single and double support are summed apart; shares follow their
// definition; ticks outside the steady state are left out. The walk's own identity (the terms add
// up to dH_z/dt) is checked on the human preset's walk (human_gait_test.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/yaw_budget.hpp"

namespace armswing::experiment {
namespace {

// A foot wrench with force f (N) at the centre of pressure p (m) and free moment m_free (N·m).
sim::FootWrench wrench(const Eigen::Vector3d& f, const Eigen::Vector3d& p, double m_free) {
  sim::FootWrench w;
  w.f_W = f;
  w.p_W_cop = p;
  w.m_z_free = m_free;
  w.contacts = 4;
  return w;
}

TEST(YawBudget, TermsAreFreeMomentsAndTheHorizontalForcesLeverAboutTheCom) {
  const Eigen::Vector3d p_W_com(1.0, 0.0, 0.9);
  std::array<sim::FootWrench, 2> w{wrench({10.0, -20.0, 700.0}, {1.2, 0.05, 0.0}, 3.0),
                                   wrench({-5.0, 8.0, 100.0}, {0.7, -0.05, 0.0}, -1.0)};
  const YawTerms t = yawTerms(w, p_W_com);
  EXPECT_DOUBLE_EQ(t.free, 2.0);
  // (d × f)_z = d_x f_y − d_y f_x per foot.
  EXPECT_NEAR(t.lever, (0.2 * -20.0 - 0.05 * 10.0) + (-0.3 * 8.0 - -0.05 * -5.0), 1e-12);
  // A foot in the air carries nothing, whatever its fields hold.
  w[1].contacts = 0;
  EXPECT_NEAR(yawTerms(w, p_W_com).lever, 0.2 * -20.0 - 0.05 * 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(yawTerms(w, p_W_com).free, 3.0);
}

TEST(YawBudget, PairsEachStepsMomentumChangeWithTheWrenchesItStartsFrom) {
  // Single support on the left foot; H_z grows by free + lever of the tick before, exactly, except
  // for a residual of 0.5 N·m on every other step.
  YawBudgetTally tally;
  TickRecord r;
  r.contacts.foot = {gait::FootPhase::Flat, gait::FootPhase::None};
  r.p_W_com = Eigen::Vector3d(0.0, 0.0, 0.9);
  const double dt = 1e-3;
  double h = 0.0, sum_rate2 = 0.0, sum_free_rate = 0.0, sum_res2 = 0.0;
  for (int k = 0; k < 200; ++k) {
    r.time = k * dt;
    r.h_z.h_z_total = h;
    const double m_free = std::sin(0.05 * k), f_x = 40.0 * std::cos(0.03 * k);
    r.wrench_meas = {wrench({f_x, 0.0, 700.0}, {0.0, 0.05, 0.0}, m_free), sim::FootWrench{}};
    tally.add(r, true);
    const double lever = -0.05 * f_x, residual = k % 2 ? 0.5 : 0.0;
    const double rate = m_free + lever + residual;
    if (k < 199) sum_rate2 += rate * rate, sum_free_rate += m_free * rate, sum_res2 += residual * residual;
    h += dt * rate;
  }
  const YawBudgetBySupport b = tally.result();
  EXPECT_EQ(b[0].ticks, 199);
  EXPECT_EQ(b[1].ticks, 0);
  EXPECT_TRUE(std::isnan(b[1].rms_rate_Nm));
  EXPECT_NEAR(b[0].rms_rate_Nm, std::sqrt(sum_rate2 / 199), 1e-9);
  EXPECT_NEAR(b[0].rms_residual_Nm, std::sqrt(sum_res2 / 199), 1e-9);
  EXPECT_NEAR(b[0].free_share, sum_free_rate / sum_rate2, 1e-9);
  // The shares and the residual's add up to one.
  const double residual_share = 1.0 - b[0].free_share - b[0].lever_share;
  EXPECT_GT(residual_share, 0.0);
  EXPECT_LT(residual_share, 0.5);
}

TEST(YawBudget, DoubleSupportAndTicksOutsideTheSteadyStateAreApart) {
  YawBudgetTally tally;
  TickRecord r;
  r.contacts.foot = {gait::FootPhase::Toe, gait::FootPhase::Heel};
  for (int k = 0; k < 10; ++k) {
    r.time = k * 1e-3;
    r.h_z.h_z_total = 0.01 * k;
    r.wrench_meas = {wrench({0.0, 0.0, 300.0}, {0.0, 0.0, 0.0}, 10.0), sim::FootWrench{}};
    tally.add(r, k >= 5);  // the change from tick k to k + 1 counts when tick k is steady
  }
  const YawBudgetBySupport b = tally.result();
  EXPECT_EQ(b[0].ticks, 0);
  EXPECT_EQ(b[1].ticks, 4);
  EXPECT_NEAR(b[1].rms_rate_Nm, 10.0, 1e-9);
  EXPECT_NEAR(b[1].free_share, 1.0, 1e-9);
  EXPECT_NEAR(b[1].rms_residual_Nm, 0.0, 1e-9);
}

}  // namespace
}  // namespace armswing::experiment
