// The controller's foot-moment policy for a config's control.foot_moment and
// control.foot_moment_limit: one translation, used by the walk and the live viewer.
#pragma once

#include "experiment/config.hpp"
#include "wbc/controller.hpp"

namespace armswing::experiment {

// free: not limited; zero: limited to 0 N·m; limit: limited to control.foot_moment_limit N·m.
wbc::FootMomentPolicy footMomentPolicy(const Config::Control& control);

}  // namespace armswing::experiment
