// Identities 3-6 of controller-math.md §5 for every contact type (flat sole, heel or toe line,
// point) alone and in mixed pairs, on the full human.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>

#include "../support/contact_sets.hpp"
#include "../support/human_fixture.hpp"
#include "model/human_model.hpp"
#include "robot/robot_view.hpp"
#include "wbc/controller.hpp"

namespace armswing {
namespace {

using test::HumanFixture;

// A controller over the fixture's state with generous torque limits (no clipping).
struct ControllerRig {
  HumanFixture f;
  robot::RobotView view{f.model.get()};
  experiment::WalkFrames frames = experiment::walkFrames(f.model.get());
  std::unique_ptr<wbc::WholeBodyController> ctrl;
  wbc::TaskReference ref;

  explicit ControllerRig(const std::string& set_name) {
    const mjModel* m = f.model.get();
    view.update(f.data->qpos, f.data->qvel);
    Eigen::VectorXd q_nom = Eigen::Map<const Eigen::VectorXd>(f.data->qpos + 7, m->nu);
    q_nom.array() += 0.1;  // posture pulls somewhere, so its torque is not zero
    // The controller refuses a nominal angle inside a range margin: keep each one outside it.
    const double margin = 0.2;
    for (int i = 0; i < m->nu; ++i) {
      const int j = m->actuator_trnid[2 * i];
      if (m->jnt_limited[j]) q_nom[i] = std::clamp(q_nom[i], m->jnt_range[2 * j] + margin, m->jnt_range[2 * j + 1] - margin);
    }
    ctrl = test::makePaperController(view, frames, q_nom, Eigen::VectorXd::Constant(m->nu, 1e9),
                                     Eigen::VectorXd::Constant(m->nu, margin));
    // References a little away from the current state, with feed-forward terms.
    using namespace experiment;
    ref = test::holdReference(*ctrl, view, frames, test::contactSetNamed(frames, set_name), 0.03);
    ref.targets[kTaskComX].x[0] += 0.01;
    ref.targets[kTaskComY].x[0] -= 0.02;
    ref.targets[kTaskComX].v[0] = 0.1;
    ref.targets[kTaskComY].v[0] = 0.05;
    ref.targets[kTaskComX].a[0] = 0.3;
    ref.targets[kTaskComY].a[0] = -0.2;
    ref.targets[kTaskPelvisZ].x[0] -= 0.01;
    ref.targets[kTaskPelvisOri].R = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    ref.targets[kTaskChestOri].R = Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()).toRotationMatrix();
    ref.targets[kTaskHeadOri].R = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
    for (int task : {kTaskSwingPosL, kTaskSwingPosR}) {
      ref.targets[task].x += Eigen::Vector3d(0.02, 0.0, 0.0);
      ref.targets[task].v = Eigen::Vector3d(0.3, 0.0, 0.1);
      ref.targets[task].a = Eigen::Vector3d(1.0, 0.0, -0.5);
    }
  }

  // q̈ and λ from the KKT system [A −J_cᵀ; J_c 0][q̈; λ] = [Sᵀτ − b − g; −J̇_c q̇], solved densely.
  void solveKkt(const Eigen::VectorXd& tau, Eigen::VectorXd& qdd, Eigen::VectorXd& lambda) const {
    const wbc::ContactSpace& cs = ctrl->contactSpace(ref.contacts);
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
  Eigen::VectorXd taskAcceleration(const Eigen::VectorXd& tau) const {
    Eigen::VectorXd qdd, lambda;
    solveKkt(tau, qdd, lambda);
    return ctrl->taskJacobian(ref.contacts) * qdd + ctrl->taskBiasAcceleration(ref.contacts);
  }
};

// Test names of the contact sets.
std::string setName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

class Identities : public ::testing::TestWithParam<std::string> {};

TEST_P(Identities, ContactDynamicsEqualKktSolve) {
  ControllerRig rig(GetParam());
  ASSERT_EQ(rig.ctrl->compute(rig.ref).status, wbc::ControlStatus::Ok);
  const wbc::ContactSpace& cs = rig.ctrl->contactSpace(rig.ref.contacts);
  const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(rig.view.nu(), -20, 30);
  Eigen::VectorXd qdd_kkt, lambda_kkt, qdd;
  rig.solveKkt(tau, qdd_kkt, lambda_kkt);
  rig.ctrl->predictAcceleration(rig.ref.contacts, tau, qdd);
  const Eigen::VectorXd lambda = cs.lambdaDrift() - cs.JbarcT().rightCols(rig.view.nu()) * tau;
  Eigen::VectorXd lambda_op(cs.rows());
  cs.wrench(tau, lambda_op);
  EXPECT_LT((qdd - qdd_kkt).norm(), 1e-9 * (1 + qdd_kkt.norm()));
  EXPECT_LT((lambda - lambda_kkt).norm(), 1e-9 * (1 + lambda_kkt.norm()));
  EXPECT_LT((lambda_op - lambda_kkt).norm(), 1e-9 * (1 + lambda_kkt.norm()));
  // Contact consistency: the contacts do not accelerate.
  EXPECT_LT((cs.Jc() * qdd + cs.JcDotQdot()).norm(), 1e-9);
  // Φ has rank k − d, d = c − rank J_c,base: the constraints left on the actuated joints.
  const int base_rank = static_cast<int>(Eigen::FullPivLU<Eigen::MatrixXd>(cs.Jc().leftCols(6)).rank());
  EXPECT_EQ(cs.phiRank(), rig.view.nu() - (cs.rows() - base_rank));
  // The base from six rows by LU: a sole first, or an edge and a second contact's normal force
  // (off the edge's line, as in every set here; ContactSpaceInvariants has the aligned heels).
  const wbc::ContactType first = cs.contacts()[0].type;
  EXPECT_EQ(cs.fastPath(), first == wbc::ContactType::Sole6 || (first == wbc::ContactType::Line5 && cs.contacts().size() == 2));
}

TEST_P(Identities, InternalWrenchesChangeNoAcceleration) {
  ControllerRig rig(GetParam());
  ASSERT_EQ(rig.ctrl->compute(rig.ref).status, wbc::ControlStatus::Ok);
  const wbc::ContactSpace& cs = rig.ctrl->contactSpace(rig.ref.contacts);
  const Eigen::MatrixXd Z = cs.internalWrenches();
  // They balance on the base, and a torque J_c,actᵀ Z y moves λ by −Z y and leaves q̈.
  EXPECT_LT((cs.Jc().leftCols(6).transpose() * Z).norm(), 1e-9 * (1 + Z.norm()));
  const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(rig.view.nu(), -20, 30);
  Eigen::VectorXd qdd, lambda, qdd2, lambda2;
  rig.solveKkt(tau, qdd, lambda);
  const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(Z.cols(), 10, -5);
  rig.solveKkt(tau + cs.Jc().rightCols(rig.view.nu()).transpose() * Z * y, qdd2, lambda2);
  EXPECT_LT((qdd2 - qdd).norm(), 1e-9 * (1 + qdd.norm()));
  EXPECT_LT((lambda2 - (lambda - Z * y)).norm(), 1e-9 * (1 + lambda.norm()));
}

TEST_P(Identities, TaskTorqueRealizesCommandedAcceleration) {
  ControllerRig rig(GetParam());
  const wbc::ControlResult& res = rig.ctrl->compute(rig.ref);
  ASSERT_EQ(res.status, wbc::ControlStatus::Ok);
  const Eigen::VectorXd xdd = rig.taskAcceleration(res.tau);
  const Eigen::VectorXd& xdd_ref = rig.ctrl->taskAccelerationRef(rig.ref.contacts);
  EXPECT_EQ(xdd.size(), rig.ctrl->taskRows(rig.ref.contacts));
  EXPECT_LT((xdd - xdd_ref).norm(), 1e-7 * (1 + xdd_ref.norm())) << (xdd - xdd_ref).transpose();
}

TEST_P(Identities, NullSpaceTorqueLeavesTasksUnchanged) {
  ControllerRig rig(GetParam());
  const wbc::ControlResult& res = rig.ctrl->compute(rig.ref);
  const Eigen::VectorXd tau = res.tau;
  const Eigen::VectorXd xdd = rig.taskAcceleration(tau);
  std::srand(7);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd tau0 = 50.0 * Eigen::VectorXd::Random(rig.view.nu());
    const Eigen::VectorXd xdd2 = rig.taskAcceleration(tau + rig.ctrl->taskNullSpaceT(rig.ref.contacts) * tau0);
    EXPECT_LT((xdd2 - xdd).norm(), 1e-7 * (1 + xdd.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(ContactSets, Identities, ::testing::ValuesIn(test::kAllContactSets), setName);

class MomentIdentities : public ::testing::TestWithParam<std::string> {};

TEST_P(MomentIdentities, ConstraintHoldsMomentAndKeepsTasks) {
  ControllerRig rig(GetParam());
  const Eigen::VectorXd xdd_free = [&] {
    rig.ctrl->setFootMomentPolicy({false, 0.0});
    return rig.taskAcceleration(rig.ctrl->compute(rig.ref).tau);
  }();
  // m_z = w·λ about the stance contact's site (W z).
  const wbc::ContactSpace& cs = rig.ctrl->contactSpace(rig.ref.contacts);
  Eigen::VectorXd w(cs.rows());
  wbc::momentZWeights(rig.view, cs.contacts()[0], w);
  const bool point = cs.contacts()[0].type == wbc::ContactType::Point3;
  EXPECT_EQ(w.isZero(), point);
  for (double limit : {0.0, 2.0}) {
    rig.ctrl->setFootMomentPolicy({true, limit});
    const wbc::ControlResult& res = rig.ctrl->compute(rig.ref);
    ASSERT_EQ(res.status, wbc::ControlStatus::Ok);
    Eigen::VectorXd qdd, lambda;
    rig.solveKkt(res.tau, qdd, lambda);
    EXPECT_LE(std::abs(w.dot(lambda)), limit + 1e-7) << "limit " << limit << " m_z,task " << res.m_z_task;
    EXPECT_NEAR(w.dot(lambda), res.m_z_pred, 1e-7);
    const Eigen::VectorXd xdd = rig.ctrl->taskJacobian(rig.ref.contacts) * qdd +
                                rig.ctrl->taskBiasAcceleration(rig.ref.contacts);
    EXPECT_LT((xdd - xdd_free).norm(), 1e-7 * (1 + xdd.norm()));
    // The reported wrench of the stance foot, moved to its contact site, has that moment.
    const int foot = rig.ref.contacts[0].type == wbc::ContactType::None ? 1 : 0;
    const Eigen::Vector3d arm = rig.view.p_W_site(rig.frames.sole_site[foot]) - rig.view.p_W_site(cs.contacts()[0].site);
    const Eigen::Matrix<double, 6, 1>& wr = res.wrench_pred[foot];
    EXPECT_NEAR(wr[5] + arm.cross(wr.head<3>()).z(), res.m_z_pred, 1e-7);
  }
  // The free moment is far from zero in this state (a point contact carries none), so the test
  // above is not vacuous.
  rig.ctrl->setFootMomentPolicy({false, 0.0});
  const double m_z_free = rig.ctrl->compute(rig.ref).m_z_pred;
  if (point) {
    EXPECT_EQ(m_z_free, 0.0);
  } else {
    EXPECT_GT(std::abs(m_z_free), 2.5);
  }
}

INSTANTIATE_TEST_SUITE_P(SingleContact, MomentIdentities, ::testing::ValuesIn(test::kSingleContactSets), setName);

class DoubleSupportMoment : public ::testing::TestWithParam<std::string> {};

// control.foot_moment_phases=all with both feet in contact: each foot's own vertical moment is held
// at its load share of the limit, the tasks are met as with the moment free, and the feet's total
// vertical moment about the load-weighted point stays within what the couple may carry.
TEST_P(DoubleSupportMoment, EachFootsMomentHeldAndTasksKept) {
  ControllerRig rig(GetParam());
  const wbc::ContactSpace& cs = rig.ctrl->contactSpace(rig.ref.contacts);
  ASSERT_EQ(cs.contacts().size(), 2u);
  // Each contact's m_z = a_i·λ about its own site, and the total M about p_load.
  const auto footMoments = [&](const Eigen::VectorXd& lambda, double share_left, double& total) {
    std::array<double, 2> m_z{};
    Eigen::Vector3d p_load = Eigen::Vector3d::Zero(), p[2];
    std::array<double, 2> share{};
    for (int i = 0; i < 2; ++i) {
      p[i] = rig.view.p_W_site(cs.contacts()[i].site);
      share[i] = rig.ref.contacts[0] == cs.contacts()[i] ? share_left : 1.0 - share_left;
      p_load += share[i] * p[i];
    }
    total = 0.0;
    for (int i = 0; i < 2; ++i) {
      const int rows = wbc::contactRows(cs.contacts()[i].type), row = cs.rowOffset(i);
      Eigen::VectorXd a(rows);
      wbc::momentZWeights(rig.view, cs.contacts()[i], a);
      m_z[i] = a.dot(lambda.segment(row, rows));
      const Eigen::Vector3d f = lambda.segment<3>(row);
      total += m_z[i] + (p[i] - p_load).cross(f).z();
    }
    return m_z;
  };
  const double weight = rig.view.totalMass() * 9.81;
  const double feet_apart =
      (rig.view.p_W_site(cs.contacts()[0].site) - rig.view.p_W_site(cs.contacts()[1].site)).head<2>().norm();
  for (double share_left : {0.5, 0.05}) {
    rig.ref.load_share_left = share_left;
    rig.ctrl->setFootMomentPolicy({false, 0.0});
    const wbc::ControlResult& free = rig.ctrl->compute(rig.ref);
    ASSERT_EQ(free.status, wbc::ControlStatus::Ok);
    const Eigen::VectorXd xdd_free = rig.taskAcceleration(free.tau);
    Eigen::VectorXd qdd, lambda;
    rig.solveKkt(free.tau, qdd, lambda);
    double total_free = 0.0;
    const std::array<double, 2> m_free = footMoments(lambda, share_left, total_free);
    for (double limit : {0.0, 2.0}) {
      rig.ctrl->setFootMomentPolicy({true, limit, 1.0, true});
      const wbc::ControlResult& res = rig.ctrl->compute(rig.ref);
      ASSERT_EQ(res.status, wbc::ControlStatus::Ok);
      rig.solveKkt(res.tau, qdd, lambda);
      double total = 0.0;
      const std::array<double, 2> m_z = footMoments(lambda, share_left, total);
      const double bound = limit + 0.2 * std::min(share_left, 1.0 - share_left) * weight * feet_apart;
      EXPECT_LE(std::abs(total), bound + 1e-7) << "share " << share_left << " limit " << limit;
      EXPECT_NEAR(total, res.m_z_pred, 1e-7);
      for (int i = 0; i < 2; ++i) {
        const double share = rig.ref.contacts[0] == cs.contacts()[i] ? share_left : 1.0 - share_left;
        EXPECT_LE(std::abs(m_z[i]), share * limit + 1e-3) << "contact " << i << " share " << share_left;
      }
      EXPECT_LT((rig.taskAcceleration(res.tau) - xdd_free).norm(), 1e-7 * (1 + xdd_free.norm()));
    }
    // Free with `all`: the motion and so M are free's; the couple takes M up to its capacity C and
    // each foot its load share of the rest.
    rig.ctrl->setFootMomentPolicy({false, 0.0, 1.0, true});
    const wbc::ControlResult& shared = rig.ctrl->compute(rig.ref);
    ASSERT_EQ(shared.status, wbc::ControlStatus::Ok);
    rig.solveKkt(shared.tau, qdd, lambda);
    double total_shared = 0.0;
    const std::array<double, 2> m_shared = footMoments(lambda, share_left, total_shared);
    EXPECT_NEAR(total_shared, total_free, 1e-7);
    EXPECT_LT((rig.taskAcceleration(shared.tau) - xdd_free).norm(), 1e-7 * (1 + xdd_free.norm()));
    const double couple = 0.2 * std::min(share_left, 1.0 - share_left) * weight * feet_apart;
    const double rest = std::copysign(std::max(std::abs(total_free) - couple, 0.0), total_free);
    for (int i = 0; i < 2; ++i) {
      const double share = rig.ref.contacts[0] == cs.contacts()[i] ? share_left : 1.0 - share_left;
      // A point contact carries no moment: its share goes to the other foot's couple residual.
      if (cs.contacts()[i].type != wbc::ContactType::Point3) {
        EXPECT_NEAR(m_shared[i], share * rest, 1e-3) << i;
      }
    }
    // Not vacuous: with the moment free the feet's moments are far from zero here (a point
    // contact carries none), and the total is beyond the bound at the lopsided share.
    EXPECT_GT(std::max(std::abs(m_free[0]), std::abs(m_free[1])), 1.0) << "share " << share_left;
    if (share_left < 0.1) {
      EXPECT_GT(std::abs(total_free), 0.2 * 0.05 * weight * feet_apart);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(TwoContacts, DoubleSupportMoment, ::testing::Values("Double", "HeelFlat", "ToeHeel", "PointFlat"),
                         setName);

}  // namespace
}  // namespace armswing
