// Near-singular configurations: as the knees straighten, the pelvis-height task loses rank.
// The controller must then either give finite torques or say which matrix is singular
// (ControlStatus), never a non-finite torque reported as Ok.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "../support/human_fixture.hpp"
#include "model/human_model.hpp"
#include "robot/robot_view.hpp"
#include "wbc/controller.hpp"

namespace armswing {
namespace {

using wbc::ControlStatus;
using wbc::Support;

// Status and torque of one tick with both legs straightened to knee angle `knee_rad` (hips
// and ankles at zero flexion), in support `s`.
wbc::ControlResult tickWithKnees(double knee_rad, Support s) {
  test::HumanFixture f(3, 0.0, 0.1);
  const mjModel* m = f.model.get();
  namespace names = model::names;
  for (const char* side : {"_l", "_r"}) {
    for (const char* joint : {"hip_flex", "knee", "ankle_flex"}) {
      const int j = mj_name2id(m, mjOBJ_JOINT, (std::string(joint) + side).c_str());
      f.data->qpos[m->jnt_qposadr[j]] = std::string(joint) == "knee" ? knee_rad : 0.0;
    }
  }
  mj_forward(m, f.data.get());
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  const wbc::FrameIds ids{{mj_name2id(m, mjOBJ_SITE, names::kSoleSiteL), mj_name2id(m, mjOBJ_SITE, names::kSoleSiteR)},
                          mj_name2id(m, mjOBJ_BODY, names::kPelvis), mj_name2id(m, mjOBJ_BODY, names::kTorso),
                          mj_name2id(m, mjOBJ_BODY, names::kHead)};
  const Eigen::VectorXd q_nom = Eigen::Map<const Eigen::VectorXd>(f.data->qpos + 7, m->nu);
  wbc::WholeBodyController ctrl(view, ids, q_nom, Eigen::VectorXd::Constant(m->nu, 1e9),
                                Eigen::VectorXd::Constant(m->nu, 0.2), wbc::Gains{});
  ctrl.setFootMomentPolicy({true, 0.0});
  wbc::TaskReference ref;
  ref.support = s;
  ref.p_W_com = view.p_W_com().head<2>() + Eigen::Vector2d(0.01, 0.0);
  ref.z_W_pelvis = view.p_W_body(ids.pelvis).z() + 0.02;  // asks for more height than the legs have
  ref.R_W_pelvis = ref.R_W_torso = ref.R_W_head = Eigen::Matrix3d::Identity();
  ref.p_W_swing = view.p_W_site(ids.sole_site[s == Support::Left ? 1 : 0]) + Eigen::Vector3d(0.0, 0.0, 0.02);
  return ctrl.compute(ref);
}

TEST(NearSingular, StraighteningKneesGivesFiniteTorquesOrAStatus) {
  for (Support s : {Support::Double, Support::Left, Support::Right}) {
    // Bent knees: a regular tick.
    const wbc::ControlResult bent = tickWithKnees(0.3, s);
    EXPECT_EQ(bent.status, ControlStatus::Ok);
    EXPECT_TRUE(bent.tau.allFinite());
    for (double knee : {0.1, 1e-2, 1e-4, 0.0}) {
      const wbc::ControlResult r = tickWithKnees(knee, s);
      EXPECT_NE(r.status, ControlStatus::NonFinite) << "knee " << knee << " support " << int(s);
      if (r.status == ControlStatus::Ok) EXPECT_TRUE(r.tau.allFinite()) << "knee " << knee;
    }
  }
}

}  // namespace
}  // namespace armswing
