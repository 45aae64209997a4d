#include "experiment/standing_pose.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>

#include "model/human_model.hpp"

namespace armswing::experiment {

namespace {

// Rotation vector taking R to the identity (feet flat, toes along +x).
Eigen::Vector3d flatFootError(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(R.transpose()));
  return aa.angle() * aa.axis();
}

}  // namespace

double solveStandingPose(const mjModel* m, mjData* d, const StandingTarget& target) {
  namespace names = armswing::model::names;
  const int sites[2] = {mj_name2id(m, mjOBJ_SITE, names::kSoleSiteL), mj_name2id(m, mjOBJ_SITE, names::kSoleSiteR)};
  const Eigen::Vector3d goals[2] = {target.p_W_soleL, target.p_W_soleR};
  // Leg dofs: left hip..ankle are dofs 6-11, right 12-17 (model/ joint order).
  const int leg_dof0[2] = {6, 12};
  const Eigen::Vector2d mid = 0.5 * (target.p_W_soleL + target.p_W_soleR).head<2>();

  // Pelvis upright at the target height.
  d->qpos[0] = mid.x();
  d->qpos[1] = mid.y();
  d->qpos[2] = target.z_W_pelvis;
  d->qpos[3] = 1, d->qpos[4] = 0, d->qpos[5] = 0, d->qpos[6] = 0;
  // Start with bent knees: the straight leg is a singular configuration for this solve.
  for (int f = 0; f < 2; ++f) {
    double* q_leg = d->qpos + leg_dof0[f] + 1;
    q_leg[0] = 0.3, q_leg[1] = 0.0, q_leg[2] = 0.0, q_leg[3] = 0.6, q_leg[4] = 0.3, q_leg[5] = 0.0;
  }

  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, m->nv), jacr(3, m->nv);
  double residual = 0.0;
  for (int outer = 0; outer < 20; ++outer) {
    for (int iter = 0; iter < 50; ++iter) {
      mj_kinematics(m, d);
      mj_comPos(m, d);
      residual = 0.0;
      for (int f = 0; f < 2; ++f) {
        const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * sites[f]);
        const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * sites[f]);
        Eigen::Matrix<double, 6, 1> e;
        e << goals[f] - p, flatFootError(R);
        residual = std::max(residual, e.cwiseAbs().maxCoeff());
        mj_jacSite(m, d, jacp.data(), jacr.data(), sites[f]);
        Eigen::Matrix<double, 6, 6> J;
        J << jacp.middleCols(leg_dof0[f], 6), jacr.middleCols(leg_dof0[f], 6);
        const Eigen::Matrix<double, 6, 1> dq = J.fullPivLu().solve(e);
        // Leg joints are hinges: qpos index = dof index + 1 (the free joint has 7 qpos, 6 dofs).
        for (int j = 0; j < 6; ++j) d->qpos[leg_dof0[f] + 1 + j] += std::clamp(dq[j], -0.2, 0.2);
      }
      if (residual < 1e-12) break;
    }
    // Move the pelvis so the COM sits above the feet's midpoint, then re-solve the legs.
    const Eigen::Vector2d com = Eigen::Map<const Eigen::Vector2d>(d->subtree_com);
    const Eigen::Vector2d shift = mid - com;
    d->qpos[0] += shift.x();
    d->qpos[1] += shift.y();
    residual = std::max(residual, shift.cwiseAbs().maxCoeff());
    if (shift.norm() < 1e-12 && residual < 1e-12) break;
  }
  mj_kinematics(m, d);
  mj_comPos(m, d);
  return residual;
}

}  // namespace armswing::experiment
