// The short table `armswing walk` ends with: the steady state's speed and cadence, the arm joints'
// ranges, the shoulders' correlation and the stance moment, as a researcher looks for them first.
#pragma once

#include <string>

#include "experiment/arm_swing_metrics.hpp"

namespace armswing::experiment {

// The table as console lines (two-space indent, "\n"-terminated); figures without a steady state
// are "n/a", and a walk without one gets a single line saying why. `steps`: planned steps.
std::string steadyStateTable(const ArmSwingMetrics& metrics, int steps);

}  // namespace armswing::experiment
