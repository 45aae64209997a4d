// The table `armswing walk` ends with: every figure where the steady state has it, n/a where a
// figure is missing, and one line with the reason when there is no steady state.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/steady_state_table.hpp"

namespace armswing::experiment {
namespace {

TEST(SteadyStateTable, ListsSpeedCadenceArmRangesCorrelationStanceMomentAndYawBudget) {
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
  // No single-support tick summed: no yaw-budget line; with some, its shares in per cent.
  EXPECT_EQ(t.find("dH_z/dt"), std::string::npos) << t;
  m.yaw_budget[0] = {7.93, 10.2, 2.3, 0.03, 1.281, -0.284, 7524};
  EXPECT_NE(steadyStateTable(m, 20).find("dH_z/dt in single support: RMS 7.9 N·m, of which the feet's free moments "
                                         "give 128 %, the lever of their forces -28 %"),
            std::string::npos)
      << steadyStateTable(m, 20);
}

TEST(SteadyStateTable, GaitCycleLineGivesPhasesPitchesAndKnees) {
  GaitCycleMetrics g;
  EXPECT_EQ(gaitCycleLine(g), "");  // no stance counted
  g.stances = 15;
  g.heel_flat_toe = 14;
  g.sole_pitch_at_contact_deg = {14.6, 15.2};
  g.sole_pitch_at_toe_off_deg = {-50.1, -49.8};
  g.stance_knee_mid_single_support_deg = {23.4, 24.4};
  g.swing_knee_peak_deg = {std::nan(""), std::nan("")};
  const std::string t = gaitCycleLine(g);
  EXPECT_NE(t.find("gait: 14/15 stances heel -> flat -> toe; sole 15° toe-up at contact, 50° toe-down at toe-off;"),
            std::string::npos) << t;
  EXPECT_NE(t.find("stance knee 23-24° at mid single support; swing knee peak n/a°"), std::string::npos) << t;
}

TEST(SteadyStateTable, SaysWhyWhenThereIsNoSteadyState) {
  ArmSwingMetrics m;
  m.steady_valid = false;
  m.steady_invalid_reason = "the walk fell in step 2";
  EXPECT_EQ(steadyStateTable(m, 20), "  steady state: none (the walk fell in step 2)\n");
}

}  // namespace
}  // namespace armswing::experiment
