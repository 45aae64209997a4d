// Identities 3-6 of controller-math.md §5, in double and single support, on the full human.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>

#include "../support/human_fixture.hpp"
#include "model/human_model.hpp"
#include "robot/robot_view.hpp"
#include "wbc/controller.hpp"

namespace armswing {
namespace {

using test::HumanFixture;
using wbc::Support;

// A controller over the fixture's state with generous torque limits (no clipping).
struct ControllerRig {
  HumanFixture f;
  robot::RobotView view{f.model.get()};
  wbc::FrameIds ids;
  std::unique_ptr<wbc::WholeBodyController> ctrl;
  wbc::TaskReference ref;

  ControllerRig() {
    const mjModel* m = f.model.get();
    namespace names = model::names;
    ids = {{mj_name2id(m, mjOBJ_SITE, names::kSoleSiteL), mj_name2id(m, mjOBJ_SITE, names::kSoleSiteR)},
           mj_name2id(m, mjOBJ_BODY, names::kPelvis), mj_name2id(m, mjOBJ_BODY, names::kTorso),
           mj_name2id(m, mjOBJ_BODY, names::kHead)};
    view.update(f.data->qpos, f.data->qvel);
    Eigen::VectorXd q_nom = Eigen::Map<const Eigen::VectorXd>(f.data->qpos + 7, m->nu);
    q_nom.array() += 0.1;  // posture pulls somewhere, so its torque is not zero
    // The controller refuses a nominal angle inside a range margin: keep each one outside it.
    const double margin = 0.2;
    for (int i = 0; i < m->nu; ++i) {
      const int j = m->actuator_trnid[2 * i];
      if (m->jnt_limited[j]) q_nom[i] = std::clamp(q_nom[i], m->jnt_range[2 * j] + margin, m->jnt_range[2 * j + 1] - margin);
    }
    ctrl = std::make_unique<wbc::WholeBodyController>(view, ids, q_nom, Eigen::VectorXd::Constant(m->nu, 1e9),
                                                      Eigen::VectorXd::Constant(m->nu, margin), wbc::Gains{});
    // References a little away from the current state, with feed-forward terms.
    ref.p_W_com = view.p_W_com().head<2>() + Eigen::Vector2d(0.01, -0.02);
    ref.v_W_com = {0.1, 0.05};
    ref.a_W_com = {0.3, -0.2};
    ref.z_W_pelvis = view.p_W_body(ids.pelvis).z() - 0.01;
    ref.R_W_pelvis = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    ref.R_W_torso = Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()).toRotationMatrix();
    ref.R_W_head = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
    ref.p_W_swing = view.p_W_site(ids.sole_site[1]) + Eigen::Vector3d(0.02, 0.0, 0.03);
    ref.v_W_swing = {0.3, 0.0, 0.1};
    ref.a_W_swing = {1.0, 0.0, -0.5};
  }

  // q̈ and λ from the KKT system [A −J_cᵀ; J_c 0][q̈; λ] = [Sᵀτ − b − g; −J̇_c q̇], solved densely.
  void solveKkt(Support s, const Eigen::VectorXd& tau, Eigen::VectorXd& qdd, Eigen::VectorXd& lambda) const {
    const wbc::ContactSpace& cs = ctrl->contactSpace(s);
    const int n = view.nv(), k = view.nu(), c = cs.rows();
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + c, n + c);
    K.topLeftCorner(n, n) = view.A();
    K.topRightCorner(n, c) = -cs.Jc().transpose();
    K.bottomLeftCorner(c, n) = cs.Jc();
    Eigen::VectorXd rhs(n + c);
    rhs.head(n) = -view.bias();
    rhs.segment(6, k) += tau;
    rhs.tail(c) = -cs.JcDotQdot();
    const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
    qdd = sol.head(n);
    lambda = sol.tail(c);
  }

  // Task accelerations ẍ = J q̈ + J̇ q̇ for torque τ, via the KKT solve.
  Eigen::VectorXd taskAcceleration(Support s, const Eigen::VectorXd& tau) const {
    Eigen::VectorXd qdd, lambda;
    solveKkt(s, tau, qdd, lambda);
    return ctrl->taskJacobian(s) * qdd + ctrl->taskBiasAcceleration(s);
  }
};

class Identities : public ::testing::TestWithParam<Support> {};

TEST_P(Identities, ContactDynamicsEqualKktSolve) {
  ControllerRig rig;
  const Support s = GetParam();
  rig.ref.support = s;
  rig.ctrl->compute(rig.ref);
  const wbc::ContactSpace& cs = rig.ctrl->contactSpace(s);
  const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(rig.view.nu(), -20, 30);
  Eigen::VectorXd qdd_kkt, lambda_kkt, qdd;
  rig.solveKkt(s, tau, qdd_kkt, lambda_kkt);
  rig.ctrl->predictAcceleration(s, tau, qdd);
  const Eigen::VectorXd lambda = cs.lambdaDrift() - cs.JbarcT().rightCols(rig.view.nu()) * tau;
  EXPECT_LT((qdd - qdd_kkt).norm(), 1e-9 * (1 + qdd_kkt.norm()));
  EXPECT_LT((lambda - lambda_kkt).norm(), 1e-9 * (1 + lambda_kkt.norm()));
  EXPECT_LT((cs.Jc() * qdd + cs.JcDotQdot()).norm(), 1e-9);
  EXPECT_EQ(cs.phiRank(), s == Support::Double ? rig.view.nu() - 6 : rig.view.nu());
}

TEST_P(Identities, TaskTorqueRealizesCommandedAcceleration) {
  ControllerRig rig;
  const Support s = GetParam();
  rig.ref.support = s;
  const wbc::ControlResult& res = rig.ctrl->compute(rig.ref);
  ASSERT_EQ(res.status, wbc::ControlStatus::Ok);
  const Eigen::VectorXd xdd = rig.taskAcceleration(s, res.tau);
  const Eigen::VectorXd& xdd_ref = rig.ctrl->taskAccelerationRef(s);
  EXPECT_EQ(xdd.size(), wbc::WholeBodyController::taskRows(s));
  EXPECT_LT((xdd - xdd_ref).norm(), 1e-7 * (1 + xdd_ref.norm())) << (xdd - xdd_ref).transpose();
}

TEST_P(Identities, NullSpaceTorqueLeavesTasksUnchanged) {
  ControllerRig rig;
  const Support s = GetParam();
  rig.ref.support = s;
  const wbc::ControlResult& res = rig.ctrl->compute(rig.ref);
  const Eigen::VectorXd tau = res.tau;
  const Eigen::VectorXd xdd = rig.taskAcceleration(s, tau);
  std::srand(7);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd tau0 = 50.0 * Eigen::VectorXd::Random(rig.view.nu());
    const Eigen::VectorXd xdd2 = rig.taskAcceleration(s, tau + rig.ctrl->taskNullSpaceT(s) * tau0);
    EXPECT_LT((xdd2 - xdd).norm(), 1e-7 * (1 + xdd.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(Supports, Identities, ::testing::Values(Support::Double, Support::Left, Support::Right),
                         [](const auto& info) {
                           return std::string(info.param == Support::Double ? "Double"
                                              : info.param == Support::Left ? "Left"
                                                                            : "Right");
                         });

class MomentIdentities : public ::testing::TestWithParam<Support> {};

TEST_P(MomentIdentities, ConstraintHoldsMomentAndKeepsTasks) {
  ControllerRig rig;
  const Support s = GetParam();
  rig.ref.support = s;
  const Eigen::VectorXd xdd_free = [&] {
    rig.ctrl->setFootMomentPolicy({false, 0.0});
    return rig.taskAcceleration(s, rig.ctrl->compute(rig.ref).tau);
  }();
  for (double limit : {0.0, 2.0}) {
    rig.ctrl->setFootMomentPolicy({true, limit});
    const wbc::ControlResult& res = rig.ctrl->compute(rig.ref);
    Eigen::VectorXd qdd, lambda;
    rig.solveKkt(s, res.tau, qdd, lambda);
    // The stance foot's world-z moment is row 5 of its wrench.
    EXPECT_LE(std::abs(lambda[5]), limit + 1e-7) << "limit " << limit << " m_z,task " << res.m_z_task;
    EXPECT_NEAR(lambda[5], res.m_z_pred, 1e-7);
    const Eigen::VectorXd xdd = rig.ctrl->taskJacobian(s) * qdd + rig.ctrl->taskBiasAcceleration(s);
    EXPECT_LT((xdd - xdd_free).norm(), 1e-7 * (1 + xdd.norm()));
  }
  // The free moment is far from zero in this state, so the test above is not vacuous.
  rig.ctrl->setFootMomentPolicy({false, 0.0});
  EXPECT_GT(std::abs(rig.ctrl->compute(rig.ref).m_z_pred), 2.5);
}

INSTANTIATE_TEST_SUITE_P(SingleSupport, MomentIdentities, ::testing::Values(Support::Left, Support::Right),
                         [](const auto& info) { return std::string(info.param == Support::Left ? "Left" : "Right"); });

}  // namespace
}  // namespace armswing
