// The foot-moment share, the edge's yaw friction bound and the per-joint posture gains: with
// control.foot_moment=share the stance foot keeps that share of the moment the tasks and posture
// would give it (the null space cancels the rest); an edge is never asked for more yaw than its
// friction holds; a joint's own posture gains replace the common ones for that joint alone; and
// the config keys map onto all three.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "../support/contact_sets.hpp"
#include "../support/human_fixture.hpp"
#include "experiment/foot_moment_policy.hpp"
#include "model/human_model.hpp"
#include "robot/robot_view.hpp"
#include "sim/world.hpp"
#include "wbc/controller.hpp"

namespace armswing {
namespace {

// The human in quiet standing with its arms moving (so the posture level turns the stance foot),
// and a controller with the paper's tasks on it.
struct ShareRig {
  test::HumanFixture f{3, 0.02, 0.1};
  std::unique_ptr<robot::RobotView> view;
  experiment::WalkFrames frames;
  std::unique_ptr<wbc::WholeBodyController> ctrl;
  int elbow_l = -1;

  ShareRig() {
    mjModel* m = f.model.get();
    const int k = m->nu;
    Eigen::VectorXd torque_limit(k), margin = Eigen::VectorXd::Zero(k);
    for (int i = 0; i < k; ++i) {
      torque_limit[i] = 1e4;  // no clipping: the identities hold exactly
      const std::string& name = f.human.joints[i].name;
      if (name == "elbow_l") elbow_l = i;
      if (name.rfind("shoulder_flex_", 0) == 0) f.data->qvel[6 + i] = name == "shoulder_flex_l" ? 1.5 : -1.0;
    }
    mj_forward(m, f.data.get());
    view = std::make_unique<robot::RobotView>(m);
    view->update(f.data->qpos, f.data->qvel);
    frames = experiment::walkFrames(m);
    const Eigen::VectorXd q_nom = Eigen::Map<const Eigen::VectorXd>(f.data->qpos + 7, k);
    ctrl = test::makePaperController(*view, frames, q_nom, torque_limit, margin);
  }

  // The result of one single-support tick under `policy` in the named contact set.
  const wbc::ControlResult& tick(const wbc::FootMomentPolicy& policy, const std::string& set = "Left") {
    ctrl->setFootMomentPolicy(policy);
    const wbc::ControlResult& r = ctrl->compute(test::holdReference(*ctrl, *view, frames, test::contactSetNamed(frames, set)));
    EXPECT_EQ(r.status, wbc::ControlStatus::Ok);
    return r;
  }
  // The stance moment m_z (N·m) predicted on one single-support tick under `policy`.
  double stanceMoment(const wbc::FootMomentPolicy& policy, const std::string& set = "Left") {
    return tick(policy, set).m_z_pred;
  }
};

TEST(MomentShare, TheFootKeepsItsShareOfTheFreeMoment) {
  ShareRig rig;
  const double inf = std::numeric_limits<double>::infinity();
  const double m_free = rig.stanceMoment({false, 0.0});
  ASSERT_GT(std::abs(m_free), 0.5) << "the moving arms must turn the foot for this test to mean anything";
  for (double share : {0.0, 0.3, 0.7, 1.0}) {
    EXPECT_NEAR(rig.stanceMoment({true, inf, share}), share * m_free, 1e-6 * std::abs(m_free) + 1e-9) << share;
  }
  // A bound still applies on top of the share.
  EXPECT_NEAR(std::abs(rig.stanceMoment({true, 0.1 * std::abs(m_free), 0.5})), 0.1 * std::abs(m_free), 1e-6);
}

// On an edge the stance moment is held within the edge's yaw friction, edge_yaw_friction_m × the
// normal force, whatever the policy (free included); where that bound is loose the free moment is
// kept to rounding, and on a flat sole the bound never acts.
TEST(EdgeFriction, AnEdgeIsNeverAskedForMoreYawThanItsFrictionHolds) {
  ShareRig rig;
  wbc::FootMomentPolicy free_policy;
  const wbc::ControlResult& r_free = rig.tick(free_policy, "ToeRight");
  const double m_free = r_free.m_z_pred, f_z = r_free.wrench_pred[1][wbc::kWrenchRowForceZ];
  ASSERT_GT(std::abs(m_free), 0.5) << "the moving arms must turn the foot for this test to mean anything";
  ASSERT_GT(f_z, 100.0);
  EXPECT_FALSE(r_free.edge_friction_bound);
  // A bound at a quarter of the free moment: m_z sits on it, with the same sign; the flag says so.
  wbc::FootMomentPolicy edge = free_policy;
  edge.edge_yaw_friction_m = 0.25 * std::abs(m_free) / f_z;
  const wbc::ControlResult& r_edge = rig.tick(edge, "ToeRight");
  const double bound = edge.edge_yaw_friction_m * r_edge.wrench_pred[1][wbc::kWrenchRowForceZ];
  EXPECT_NEAR(r_edge.m_z_pred, std::copysign(bound, m_free), 0.02 * bound);
  EXPECT_TRUE(r_edge.edge_friction_bound);
  // A loose bound keeps the free moment; a tighter policy bound wins over it.
  edge.edge_yaw_friction_m = 10.0 * std::abs(m_free) / f_z;
  EXPECT_NEAR(rig.stanceMoment(edge, "ToeRight"), m_free, 1e-6 * std::abs(m_free));
  EXPECT_FALSE(rig.tick(edge, "ToeRight").edge_friction_bound);
  wbc::FootMomentPolicy zero{true, 0.0};
  zero.edge_yaw_friction_m = edge.edge_yaw_friction_m;
  EXPECT_NEAR(rig.stanceMoment(zero, "ToeRight"), 0.0, 1e-6);
  // A flat sole is not an edge: the free moment stands.
  edge.edge_yaw_friction_m = 1e-6;
  EXPECT_NEAR(rig.stanceMoment(edge, "Left"), rig.stanceMoment(free_policy, "Left"), 1e-9);
}

TEST(JointPostureGains, OneJointsGainsChangeOnlyWhatThatJointAsksFor) {
  ShareRig rig;
  const wbc::TaskReference ref = test::holdReference(*rig.ctrl, *rig.view, rig.frames, test::contactSetNamed(rig.frames, "Double"));
  const Eigen::VectorXd tau_common = rig.ctrl->compute(ref).tau;
  // The common gains set per joint change nothing, bit for bit.
  const wbc::Gains g;
  rig.ctrl->setJointPostureGains(rig.elbow_l, g.posture_kp, g.posture_kd);
  EXPECT_EQ(rig.ctrl->compute(ref).tau, tau_common);
  // A stiffer, more damped elbow: the torques change (the arms are moving).
  rig.ctrl->setJointPostureGains(rig.elbow_l, 400.0, 40.0);
  EXPECT_GT((rig.ctrl->compute(ref).tau - tau_common).norm(), 1e-6);
  EXPECT_THROW(rig.ctrl->setJointPostureGains(-1, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(rig.ctrl->setJointPostureGains(rig.elbow_l, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(rig.ctrl->setJointPostureGains(static_cast<int>(rig.f.human.joints.size()), 1.0, 1.0), std::invalid_argument);
}

TEST(MomentShare, ConfigKeysMapOntoThePolicyAndTheArmGains) {
  experiment::Config c;
  c.control.foot_moment = experiment::FootMomentMode::Share;
  c.control.foot_moment_share = 0.7;
  const wbc::FootMomentPolicy p = experiment::footMomentPolicy(c.control, 0.1, 1.0);
  EXPECT_TRUE(p.limited);
  EXPECT_TRUE(std::isinf(p.limit_Nm));
  EXPECT_DOUBLE_EQ(p.share, 0.7);
  // The paper's modes keep the whole moment's share.
  c.control.foot_moment = experiment::FootMomentMode::Limit;
  EXPECT_DOUBLE_EQ(experiment::footMomentPolicy(c.control, 0.1, 1.0).share, 1.0);
  // The edge's yaw friction: margin × the feet's friction × half the sole's width; the feet get
  // the lowest ground friction, the floor's or the patch's.
  c.control.edge_friction = 0.5;
  sim::WorldOptions ground;
  ground.friction = 0.8;
  EXPECT_DOUBLE_EQ(experiment::footMomentPolicy(c.control, 0.1, ground.feetFriction()).edge_yaw_friction_m,
                   0.5 * 0.8 * 0.05);
  ground.patch_friction = 0.2;
  EXPECT_DOUBLE_EQ(experiment::footMomentPolicy(c.control, 0.1, ground.feetFriction()).edge_yaw_friction_m,
                   0.5 * 0.2 * 0.05);
  ground.patch_friction = 1.5;
  EXPECT_DOUBLE_EQ(ground.feetFriction(), 0.8);
  c.control.edge_friction = 0.0;
  EXPECT_EQ(experiment::footMomentPolicy(c.control, 0.1, 1.0).edge_yaw_friction_m, 0.0);
  c.control.shoulder_flex_kp = 4.0;
  c.control.shoulder_kp = 1600.0;
  EXPECT_DOUBLE_EQ(experiment::armPostureKp(c.control, "shoulder_flex_l"), 4.0);
  EXPECT_DOUBLE_EQ(experiment::armPostureKp(c.control, "shoulder_rot_r"), 1600.0);
  EXPECT_DOUBLE_EQ(experiment::armPostureKp(c.control, "shoulder_add_l"), 1600.0);
  EXPECT_LT(experiment::armPostureKp(c.control, "elbow_l"), 0.0);  // not set: the common gains
  EXPECT_LT(experiment::armPostureKp(c.control, "knee_l"), 0.0);
}

}  // namespace
}  // namespace armswing
