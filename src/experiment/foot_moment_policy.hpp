// The controller's foot-moment policy for a config's control.foot_moment, foot_moment_limit,
// foot_moment_share and foot_moment_phases, and the arm joints' posture stiffness: one
// translation, used by the walk and the live viewer.
#pragma once

#include <string>

#include "experiment/config.hpp"
#include "wbc/controller.hpp"

namespace armswing::experiment {

// free: not limited; zero: limited to 0 N·m; limit: limited to control.foot_moment_limit N·m;
// share: the foot keeps control.foot_moment_share of its free moment, unbounded. With
// control.foot_moment_phases=all the condition also holds in double support. Whatever the
// condition, a stance edge in single support is asked for at most control.edge_friction of
// its yaw friction, μ·w/2 per newton (μ: the feet's friction coefficient, `feet_friction`,
// sim::World::feetFriction; w: the sole's width, m, `foot_width_m`).
wbc::FootMomentPolicy footMomentPolicy(const Config::Control& control, double foot_width_m, double feet_friction);

// The posture stiffness (1/s²) that control.shoulder_flex_kp, shoulder_kp or elbow_kp gives the
// joint named `joint`, or −1 where the joint keeps control.posture_kp/kd.
double armPostureKp(const Config::Control& control, const std::string& joint);

}  // namespace armswing::experiment
