// The coarse dry runs of planning (explicit midpoint over two plan samples, ticks across contact
// changes): the CoP error they reach on the dynamic and human presets is no worse than the
// tick-by-tick correction's before them (3 passes dynamic, 8 rolling), both as the coarse dry run
// reports it and when the walked plan is dry-run again tick by tick; the coarse re-run repeats
// planning's own check exactly. And the flat feet's correction step, shiftCartTableZmp, moves the
// cart-table ZMP by the error it is given, which moving the preview's input by it does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "experiment/config.hpp"
#include "experiment/walk_plan.hpp"
#include "experiment/walk_session.hpp"
#include "gait/gait_plan.hpp"

namespace armswing {
namespace {

// Plan CoP errors of the tick-by-tick correction (commit e95ae69), m.
constexpr double kDynamicTickCorrectionError_m = 0.02393;
constexpr double kHumanTickCorrectionError_m = 0.02554;

experiment::Config preset(const char* name) {
  return experiment::loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/" + name + ".yaml", {});
}

// Checks a preset's plan: coarse and tick-by-tick CoP errors within `bound_m`, close to each other.
void expectPlanWithin(const char* name, double bound_m) {
  experiment::WalkSession session(preset(name));
  const experiment::PlanCheck& planned = session.planCheck();
  ASSERT_TRUE(planned.failure.empty()) << planned.failure;
  EXPECT_LE(planned.cop_error_max_m, bound_m) << name;
  const experiment::PlanCheck coarse = session.dryRunPlan(experiment::DryRunStep::Coarse);
  EXPECT_EQ(coarse.cop_error_max_m, planned.cop_error_max_m) << name;
  EXPECT_EQ(coarse.cop_outside_max_m, planned.cop_outside_max_m) << name;
  const experiment::PlanCheck tick = session.dryRunPlan(experiment::DryRunStep::Tick);
  ASSERT_TRUE(tick.failure.empty()) << tick.failure;
  std::printf("%s: plan CoP error %.5f m (coarse), %.5f m (tick by tick); outside %.5f / %.5f m\n", name,
              planned.cop_error_max_m, tick.cop_error_max_m, planned.cop_outside_max_m, tick.cop_outside_max_m);
  EXPECT_LE(tick.cop_error_max_m, bound_m) << name;
  EXPECT_NEAR(tick.cop_error_max_m, planned.cop_error_max_m, 0.003) << name;
  EXPECT_NEAR(tick.cop_outside_max_m, planned.cop_outside_max_m, 0.001) << name;
}

TEST(WalkPlan, DynamicPresetCoarseCorrectionKeepsTheCopError) {
  expectPlanWithin("dynamic", kDynamicTickCorrectionError_m);
}

TEST(WalkPlan, HumanPresetCoarseCorrectionKeepsTheCopError) {
  expectPlanWithin("human", kHumanTickCorrectionError_m);
}

// Cart-table ZMP p − (z_c/g) p̈ of `plan` at every sample (W, m).
std::vector<Eigen::Vector2d> cartTableZmp(const gait::GaitPlan& plan, std::size_t samples) {
  const gait::GaitParams& gp = plan.params();
  std::vector<Eigen::Vector2d> out(samples);
  gait::GaitSample s;
  for (std::size_t k = 0; k < samples; ++k) {
    plan.sample(static_cast<double>(k) * gp.plan_dt, s);
    out[k] = s.p_W_com - gp.com_height / gp.gravity_mps2 * s.a_W_com;
  }
  return out;
}

// RMS of |cart-table ZMP change + error| (m) from 1 s on, once the test error has faded in: how
// far a correction is from moving the cart-table ZMP by exactly −error. (In the first samples the
// state at rest, and the preview's first jerks in answer to everything ahead, set the cart-table
// ZMP more than any one sample's offset does.)
double missRms(const gait::GaitParams& corrected, const std::vector<Eigen::Vector2d>& before,
               const std::vector<Eigen::Vector2d>& error) {
  const std::vector<Eigen::Vector2d> after = cartTableZmp(gait::GaitPlan(corrected), error.size());
  const std::size_t first = static_cast<std::size_t>(std::lround(1.0 / corrected.plan_dt));
  double sum = 0.0;
  for (std::size_t k = first; k < error.size(); ++k) sum += (after[k] - before[k] + error[k]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(error.size() - first));
}

TEST(WalkPlan, CartTableShiftMovesTheCartTableZmpByTheError) {
  // The dynamic preset's corrected plan, and an error that the preview can follow: a 2 cm sway at
  // the stride's frequency and 1 cm at half of it, faded in over the first second as a standing
  // start's is. (A one-sample jump, as at each lift-off, is what no COM follows; the dry runs
  // bound what chasing it costs, WalkPlan.*CoarseCorrectionKeepsTheCopError.)
  const experiment::WalkSession session(preset("dynamic"));
  const gait::GaitPlan& plan = session.plan();
  const gait::GaitParams& gp = plan.params();
  const std::size_t n = static_cast<std::size_t>(plan.duration() / gp.plan_dt);
  std::vector<Eigen::Vector2d> error(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * gp.plan_dt;
    const double fade = t < 1.0 ? t * t * t * (10.0 - 15.0 * t + 6.0 * t * t) : 1.0;
    error[k] = fade * Eigen::Vector2d(0.02 * std::sin(3.14159 * t / gp.half_period), 0.01 * std::cos(3.14159 * t));
  }
  const std::vector<Eigen::Vector2d> before = cartTableZmp(plan, n);
  // Moving the preview's input by −error (the fixed-point step) against solving for the offsets.
  gait::GaitParams moved = gp, shifted = gp;
  moved.zmp_offset.resize(n, Eigen::Vector2d::Zero());
  shifted.zmp_offset.resize(n, Eigen::Vector2d::Zero());
  for (std::size_t k = 0; k < n; ++k) moved.zmp_offset[k] -= error[k];
  experiment::shiftCartTableZmp(shifted, plan, error);
  const double miss_moved = missRms(moved, before, error), miss_shifted = missRms(shifted, before, error);
  std::printf("cart-table ZMP missed by %.2f mm RMS (input moved), %.2f mm RMS (shifted)\n", 1e3 * miss_moved,
              1e3 * miss_shifted);
  EXPECT_LT(miss_shifted, 0.2 * miss_moved);
  // Sample 0's cart-table ZMP is the initial state's; its offset sets the first jerk, so that
  // sample 1's moves by the error too, to 1 % of it (the error there is 2e-7 m: faded in).
  const std::vector<Eigen::Vector2d> after = cartTableZmp(gait::GaitPlan(shifted), 2);
  EXPECT_EQ(after[0], before[0]);
  EXPECT_LT((after[1] - before[1] + error[1]).norm(), 0.01 * error[1].norm() + 1e-9);
}

// A plan starting with a step of error at sample 1 (what the first correction's later offsets ask
// of the first jerk): sample 0's offset moves sample 1's cart-table ZMP by it.
TEST(WalkPlan, CartTableShiftMovesTheFirstSample) {
  const experiment::WalkSession session(preset("static"));
  const gait::GaitPlan& plan = session.plan();
  const gait::GaitParams& gp = plan.params();
  const std::size_t n = static_cast<std::size_t>(plan.duration() / gp.plan_dt);
  std::vector<Eigen::Vector2d> error(n, Eigen::Vector2d::Zero());
  for (std::size_t k = 1; k < n; ++k) error[k] = Eigen::Vector2d(0.0, 0.005);
  const std::vector<Eigen::Vector2d> before = cartTableZmp(plan, 2);
  gait::GaitParams shifted = gp;
  shifted.zmp_offset.resize(n, Eigen::Vector2d::Zero());
  experiment::shiftCartTableZmp(shifted, plan, error);
  const std::vector<Eigen::Vector2d> after = cartTableZmp(gait::GaitPlan(shifted), 2);
  std::printf("sample 1 moved by %.3f mm of the asked -5 mm\n", 1e3 * (after[1] - before[1]).y());
  EXPECT_LT((after[1] - before[1] + error[1]).norm(), 1e-4);
}

}  // namespace
}  // namespace armswing
