// The table `armswing walk` ends with: every figure where the steady state has it, n/a where a
// figure is missing, and one line with the reason when there is no steady state.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/steady_state_table.hpp"

namespace armswing::experiment {
namespace {

TEST(SteadyStateTable, ListsSpeedCadenceArmRangesCorrelationAndStanceMoment) {
  ArmSwingMetrics m;
  m.steady_valid = true;
  m.speed = 1.2345;
  m.cadence = 110.04;
  m.shoulder_range_l = 12.34;
  m.shoulder_range_r = 13.0;
  m.angle_range.fill(0.0);
  m.angle_range[kShoulderAbdL] = 4.4;
  m.angle_range[kShoulderRotR] = 6.6;
  m.angle_range[kElbowFlexL] = std::nan("");
  m.corr_shoulders = -0.954;
  m.moment_z_rms = 1.5;
  m.moment_z_peak = 3.25;
  m.moment_z_peak_all_phases = 9.5;
  const std::string t = steadyStateTable(m, 20);
  EXPECT_NE(t.find("steady state (steps 3-18): speed 1.234 m/s, cadence 110.0 steps/min"), std::string::npos) << t;
  EXPECT_NE(t.find("shoulder flexion           12.3     13.0"), std::string::npos) << t;
  EXPECT_NE(t.find("shoulder abduction          4.4      0.0"), std::string::npos) << t;
  EXPECT_NE(t.find("shoulder rotation           0.0      6.6"), std::string::npos) << t;
  EXPECT_NE(t.find("elbow flexion               n/a      0.0"), std::string::npos) << t;
  EXPECT_NE(t.find("corr(L, R) of shoulder flexion -0.95"), std::string::npos) << t;
  EXPECT_NE(t.find("RMS 1.50 N·m, peak 3.25 N·m\n"), std::string::npos) << t;
  EXPECT_NE(t.find("over all phases, transfers included: 9.50 N·m"), std::string::npos) << t;
}

TEST(SteadyStateTable, SaysWhyWhenThereIsNoSteadyState) {
  ArmSwingMetrics m;
  m.steady_valid = false;
  m.steady_invalid_reason = "the walk fell in step 2";
  EXPECT_EQ(steadyStateTable(m, 20), "  steady state: none (the walk fell in step 2)\n");
}

}  // namespace
}  // namespace armswing::experiment
