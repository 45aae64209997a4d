// The controller's foot-moment policy for a config's control.* keys.
#include "experiment/foot_moment_policy.hpp"

namespace armswing::experiment {

wbc::FootMomentPolicy footMomentPolicy(const Config::Control& control) {
  wbc::FootMomentPolicy policy;
  policy.limited = control.foot_moment != FootMomentMode::Free;
  policy.limit_Nm = control.foot_moment == FootMomentMode::Limit ? control.foot_moment_limit : 0.0;
  return policy;
}

}  // namespace armswing::experiment
