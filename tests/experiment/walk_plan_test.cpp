// The coarse dry runs of planning (explicit midpoint over two plan samples, ticks across contact
// changes): the CoP error they reach on the dynamic and human presets is no worse than the
// tick-by-tick correction's before them (3 passes dynamic, 8 rolling), both as the coarse dry run
// reports it and when the walked plan is dry-run again tick by tick; the coarse re-run repeats
// planning's own check exactly.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "experiment/config.hpp"
#include "experiment/walk_session.hpp"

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

}  // namespace
}  // namespace armswing
