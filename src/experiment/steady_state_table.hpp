// The short table `armswing walk` ends with: the steady state's speed and cadence, the arm joints'
// ranges, the shoulders' correlation, the stance moment, where the body's dH_z/dt comes from and the
// gait cycle, as a researcher looks for them first.
#pragma once

#include <string>

#include "experiment/arm_swing_metrics.hpp"
#include "experiment/gait_cycles.hpp"

namespace armswing::experiment {

// The table as console lines (two-space indent, "\n"-terminated); figures without a steady state
// are "n/a", and a walk without one gets a single line saying why. `steps`: planned steps.
std::string steadyStateTable(const ArmSwingMetrics& metrics, int steps);

// The gait cycle's console line (heel → flat → toe stances, sole pitch at contact and toe-off,
// mid-stance and swing knees, deg), or "" when no stance was counted.
std::string gaitCycleLine(const GaitCycleMetrics& gait);

}  // namespace armswing::experiment
