// The controller's guards: the pivot test shared by contact space and task inertia, non-finite
// inputs, the moment level dropped (and said so), and range keeping (its per-joint flags and
// the constructor's refusal of a nominal posture inside a range margin).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "../support/contact_sets.hpp"
#include "../support/human_fixture.hpp"
#include "model/human_model.hpp"
#include "robot/robot_view.hpp"
#include "wbc/controller.hpp"

namespace armswing {
namespace {

using wbc::ControlStatus;

// True for the shoulder and elbow joints, the ones no task holds.
bool isArmJoint(const std::string& name) { return name.rfind("shoulder_", 0) == 0 || name.rfind("elbow_", 0) == 0; }

// The human in quiet standing with its arms at their nominal angles, and a controller set up as a
// walk sets it up (model motor limits, 0.25 rad range margins on the arms, q_nominal = this pose).
struct GuardRig {
  test::HumanFixture f{3, 0.02, 0.1};
  std::unique_ptr<robot::RobotView> view;
  experiment::WalkFrames frames;
  Eigen::VectorXd q_nom, torque_limit, range_margin;
  std::unique_ptr<wbc::WholeBodyController> ctrl;

  // `before_view` may change the model (masses) before the view and controller are built.
  explicit GuardRig(const std::function<void(mjModel*, mjData*)>& before_view = {}) {
    mjModel* m = f.model.get();
    const int k = m->nu;
    torque_limit.resize(k);
    range_margin.resize(k);
    for (int i = 0; i < k; ++i) {
      const model::JointSpec& joint = f.human.joints[i];
      torque_limit[i] = joint.torque_limit_Nm;
      range_margin[i] = isArmJoint(joint.name) ? 0.25 : 0.0;
      if (isArmJoint(joint.name)) f.data->qpos[7 + i] = joint.nominal_rad;
    }
    if (before_view) before_view(m, f.data.get());
    mj_forward(m, f.data.get());
    view = std::make_unique<robot::RobotView>(m);
    view->update(f.data->qpos, f.data->qvel);
    frames = experiment::walkFrames(m);
    q_nom = Eigen::Map<const Eigen::VectorXd>(f.data->qpos + 7, k);
    ctrl = controllerWith(q_nom, range_margin);
  }

  // A controller on this rig's view with nominal angles q and range margins.
  std::unique_ptr<wbc::WholeBodyController> controllerWith(const Eigen::VectorXd& q, const Eigen::VectorXd& margin) const {
    return test::makePaperController(*view, frames, q, torque_limit, margin);
  }

  // Actuated index of a joint by name.
  int actuated(const char* name) const {
    return mj_name2id(f.model.get(), mjOBJ_JOINT, name) - 1;  // joint 0 is the free joint
  }

  // A reference that holds the current pose in the named contact set.
  wbc::TaskReference holdReference(const std::string& set) const {
    return test::holdReference(*ctrl, *view, frames, test::contactSetNamed(frames, set));
  }
};

// A symmetric positive definite matrix Q diag(1, …, 1, μ) Qᵀ whose weak eigenvector (eigenvalue
// μ) lies almost entirely on the first row: it loads the last rows only by δ.
Eigen::MatrixXd weakOnFirstRow(int n, double mu, double delta) {
  Eigen::VectorXd v = Eigen::VectorXd::Constant(n, delta);
  v[0] = 1.0;
  v.normalize();
  return Eigen::MatrixXd::Identity(n, n) - (1.0 - mu) * v * v.transpose();
}

TEST(ControllerGuards, PivotedFactorizationRevealsAWeakDirectionPlainCholeskyMisses) {
  const double mu = 1e-14, tol = wbc::ContactSpace::conditionTolerance();
  const Eigen::MatrixXd A = weakOnFirstRow(6, mu, 5e-4);
  const Eigen::LLT<Eigen::MatrixXd> llt(A);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
  // The condition number is 1/μ, yet the unpivoted pivots are about 5δ², 0.8, …, μ/δ²: ratio 4e-8.
  EXPECT_GT(wbc::choleskyPivotRatio(llt), 10 * tol);
  EXPECT_LT(wbc::choleskyPivotRatio(ldlt), 10 * mu);
  EXPECT_GT(wbc::choleskyPivotRatio(ldlt), 0.1 * mu);
  EXPECT_FALSE(wbc::wellConditioned(ldlt, tol));
  // Failed or non-finite factorizations count as singular.
  EXPECT_EQ(wbc::choleskyPivotRatio(Eigen::LLT<Eigen::MatrixXd>(-A)), 0.0);
  Eigen::MatrixXd nan = A;
  nan(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(wbc::choleskyPivotRatio(Eigen::LLT<Eigen::MatrixXd>(nan)), 0.0);
  EXPECT_EQ(wbc::choleskyPivotRatio(Eigen::LDLT<Eigen::MatrixXd>(nan)), 0.0);
  EXPECT_TRUE(wbc::wellConditioned(Eigen::LLT<Eigen::MatrixXd>(Eigen::MatrixXd::Identity(4, 4)), tol));
}

TEST(ControllerGuards, RegularTicksAreOkWithAWellConditionedTaskInertia) {
  GuardRig rig;
  for (const std::string& s : test::kAllContactSets) {
    const wbc::ControlResult& r = rig.ctrl->compute(rig.holdReference(s));
    EXPECT_EQ(r.status, ControlStatus::Ok) << s;
    EXPECT_GE(r.task_pivot_ratio, wbc::WholeBodyController::taskPivotTolerance()) << s;
    EXPECT_LE(r.task_pivot_ratio, 1.0);
  }
}

TEST(ControllerGuards, NonFiniteReferenceGivesNonFinite) {
  GuardRig rig;
  for (const char* s : {"Double", "Left", "HeelFlat", "ToeRight"}) {
    wbc::TaskReference ref = rig.holdReference(s);
    ref.targets[experiment::kTaskComY].a[0] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(rig.ctrl->compute(ref).status, ControlStatus::NonFinite) << s;
  }
  // The double-support load share feeds the internal-force solve.
  wbc::TaskReference ref = rig.holdReference("Double");
  ref.load_share_left = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rig.ctrl->compute(ref).status, ControlStatus::NonFinite);
  // And the controller recovers on the next regular tick.
  EXPECT_EQ(rig.ctrl->compute(rig.holdReference("Double")).status, ControlStatus::Ok);
}

TEST(ControllerGuards, MomentLevelIsKeptOnRegularTicks) {
  GuardRig rig;
  rig.ctrl->setFootMomentPolicy({true, 0.0});
  for (const std::string& s : test::kAllContactSets) {
    const wbc::ControlResult& r = rig.ctrl->compute(rig.holdReference(s));
    ASSERT_EQ(r.status, ControlStatus::Ok);
    EXPECT_FALSE(r.moment_level_dropped) << s;
  }
}

TEST(ControllerGuards, MomentLevelDroppedWhenNoTorqueOutsideTheTasksCanTurnTheFoot) {
  // Massless arms with rotor inertia (armature): the eight arm joints are the whole task null
  // space (18 task rows, 26 joints), and their torques no longer react on the body, so G = 0.
  GuardRig rig([](mjModel* m, mjData* d) {
    std::vector<bool> arm_body(m->nbody, false);
    for (int j = 1; j < m->njnt; ++j) {
      const char* name = mj_id2name(m, mjOBJ_JOINT, j);
      if (name && isArmJoint(name)) {
        arm_body[m->jnt_bodyid[j]] = true;
        m->dof_armature[m->jnt_dofadr[j]] = 0.05;
      }
    }
    for (int b = 1; b < m->nbody; ++b) {
      if (arm_body[m->body_parentid[b]]) arm_body[b] = true;  // parents come before children
      if (!arm_body[b]) continue;
      m->body_mass[b] = 0.0;
      for (int a = 0; a < 3; ++a) m->body_inertia[3 * b + a] = 0.0;
    }
    // mj_setConst recomputes the subtree masses at qpos0 (and leaves d there): keep the state.
    const std::vector<mjtNum> qpos(d->qpos, d->qpos + m->nq), qvel(d->qvel, d->qvel + m->nv);
    mj_setConst(m, d);
    std::copy(qpos.begin(), qpos.end(), d->qpos);
    std::copy(qvel.begin(), qvel.end(), d->qvel);
  });
  // A sole on its heel edge alone also carries its pitch task (roll_l) and drops the COM's forward
  // row (com_x): the sagittal tasks stay as many as the stance leg, lumbar and neck can drive.
  for (const char* s : {"Left", "Right", "HeelLeft"}) {
    rig.ctrl->setFootMomentPolicy({true, 0.0});
    const wbc::ControlResult& r = rig.ctrl->compute(rig.holdReference(s));
    ASSERT_EQ(r.status, ControlStatus::Ok) << s;
    EXPECT_TRUE(r.moment_level_dropped) << s;
    EXPECT_TRUE(r.tau.allFinite());
    // Not wanted, so not dropped: a free moment, or double support.
    rig.ctrl->setFootMomentPolicy({false, 0.0});
    EXPECT_FALSE(rig.ctrl->compute(rig.holdReference(s)).moment_level_dropped) << s;
  }
  rig.ctrl->setFootMomentPolicy({true, 0.0});
  EXPECT_FALSE(rig.ctrl->compute(rig.holdReference("Double")).moment_level_dropped);
}

TEST(ControllerGuards, ConstructorRefusesANominalAngleInsideItsRangeMargin) {
  GuardRig rig;
  const int elbow = rig.actuated("elbow_l");
  const int shoulder_add = rig.actuated("shoulder_add_r");
  ASSERT_GE(elbow, 0);
  ASSERT_GE(shoulder_add, 0);
  // The model's own nominal pose is accepted (the rig built a controller from it).
  EXPECT_NEAR(rig.q_nom[elbow], 0.35, 1e-12);
  // Elbow range 0…150°: 0.1 rad is inside the lower 0.25 rad margin.
  Eigen::VectorXd q = rig.q_nom;
  q[elbow] = 0.1;
  try {
    rig.controllerWith(q, rig.range_margin);
    FAIL() << "accepted a nominal angle inside the range margin";
  } catch (const std::logic_error& e) {
    // An internal invariant (the model's own pose), not bad input.
    EXPECT_EQ(dynamic_cast<const std::invalid_argument*>(&e), nullptr);
    const std::string what = e.what();
    EXPECT_NE(what.find("joint " + std::to_string(elbow)), std::string::npos) << what;
    EXPECT_NE(what.find("nominal angle 0.1 rad"), std::string::npos) << what;
    EXPECT_NE(what.find("margin 0.25 rad"), std::string::npos) << what;
    EXPECT_NE(what.find("[0, 2.61799"), std::string::npos) << what;
  }
  // Shoulder adduction range −150…30°: 0.4 rad is inside the upper margin (above 0.274 rad).
  q = rig.q_nom;
  q[shoulder_add] = 0.4;
  EXPECT_THROW(rig.controllerWith(q, rig.range_margin), std::logic_error);
  // Without a margin the same nominal angles are allowed.
  q[elbow] = 0.1;
  EXPECT_NO_THROW(rig.controllerWith(q, Eigen::VectorXd::Zero(rig.q_nom.size())));
}

TEST(ControllerGuards, InRangeMarginFlagsTheJointsInsideTheirMargin) {
  GuardRig rig;
  const int k = static_cast<int>(rig.q_nom.size());
  const int elbow = rig.actuated("elbow_r");
  mjData* d = rig.f.data.get();
  for (const char* s : {"Double", "Left", "HeelFlat", "ToeRight"}) {
    // At the nominal pose no joint is inside its margin.
    rig.view->update(d->qpos, d->qvel);
    const wbc::ControlResult& at_nominal = rig.ctrl->compute(rig.holdReference(s));
    ASSERT_EQ(at_nominal.status, ControlStatus::Ok);
    ASSERT_EQ(at_nominal.in_range_margin.size(), k);
    EXPECT_EQ(at_nominal.in_range_margin.sum(), 0);
    // The right elbow at 0.1 rad (margin 0.25 rad above its 0 limit): flagged, and only it.
    d->qpos[7 + elbow] = 0.1;
    mj_forward(rig.f.model.get(), d);
    rig.view->update(d->qpos, d->qvel);
    const wbc::ControlResult& inside = rig.ctrl->compute(rig.holdReference(s));
    ASSERT_EQ(inside.status, ControlStatus::Ok);
    for (int i = 0; i < k; ++i) EXPECT_EQ(inside.in_range_margin[i], i == elbow ? 1 : 0) << "joint " << i;
    // Back at nominal, the flag clears.
    d->qpos[7 + elbow] = rig.q_nom[elbow];
    mj_forward(rig.f.model.get(), d);
  }
}

}  // namespace
}  // namespace armswing
