// The controller's foot-moment policy for a config's control.* keys.
#include "experiment/foot_moment_policy.hpp"

#include <limits>

namespace armswing::experiment {

wbc::FootMomentPolicy footMomentPolicy(const Config::Control& control, double foot_width_m, double feet_friction) {
  wbc::FootMomentPolicy policy;
  policy.limited = control.foot_moment != FootMomentMode::Free;
  policy.limit_Nm = control.foot_moment == FootMomentMode::Limit ? control.foot_moment_limit : 0.0;
  if (control.foot_moment == FootMomentMode::Share) {
    policy.limit_Nm = std::numeric_limits<double>::infinity();
    policy.share = control.foot_moment_share;
  }
  policy.double_support = control.foot_moment_phases == FootMomentPhases::All;
  policy.edge_yaw_friction_m = control.edge_friction * feet_friction * 0.5 * foot_width_m;
  return policy;
}

double armPostureKp(const Config::Control& control, const std::string& joint) {
  const auto starts = [&](const char* prefix) { return joint.rfind(prefix, 0) == 0; };
  if (starts("shoulder_flex_")) return control.shoulder_flex_kp;
  if (starts("shoulder_add_") || starts("shoulder_rot_")) return control.shoulder_kp;
  if (starts("elbow_")) return control.elbow_kp;
  return -1.0;
}

}  // namespace armswing::experiment
