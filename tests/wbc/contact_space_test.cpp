// The contact space's factored operators equal the dense definitions of controller-math.md §2
// (Φ = S A⁻¹N_cᵀSᵀ, its pseudo-inverse by eigen-decomposition, Ū = A⁻¹N_cᵀSᵀΦ⁺) for every
// contact type alone and in mixed pairs (fast and general paths), on the full human.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "../support/contact_sets.hpp"
#include "../support/human_fixture.hpp"
#include "model/human_model.hpp"
#include "robot/robot_view.hpp"
#include "wbc/contact_space.hpp"

namespace armswing {
namespace {

using test::HumanFixture;

class ContactSpaceOperators : public ::testing::TestWithParam<std::string> {};

// Checks a computed contact space's operators against the dense definitions.
void expectDenseDefinitions(const robot::RobotView& view, const wbc::ContactSpace& cs) {
  const int n = view.nv(), k = view.nu();

  // Dense reference.
  const Eigen::MatrixXd Ainv = view.A().inverse();
  const Eigen::MatrixXd& Jc = cs.Jc();
  const Eigen::MatrixXd Lc = (Jc * Ainv * Jc.transpose()).inverse();
  const Eigen::MatrixXd AinvNcT = Ainv - Ainv * Jc.transpose() * Lc * Jc * Ainv;
  const Eigen::MatrixXd Phi = AinvNcT.bottomRightCorner(k, k);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Phi);
  const Eigen::VectorXd ev = eig.eigenvalues();
  Eigen::VectorXd inv_ev(k);
  int rank = 0;
  for (int i = 0; i < k; ++i) {
    const bool keep = ev[i] > 1e-9 * ev.maxCoeff();
    inv_ev[i] = keep ? 1.0 / ev[i] : 0.0;
    rank += keep;
  }
  const Eigen::MatrixXd PhiPinv = eig.eigenvectors() * inv_ev.asDiagonal() * eig.eigenvectors().transpose();
  const Eigen::MatrixXd Ubar = AinvNcT.rightCols(k) * PhiPinv;
  EXPECT_EQ(rank, cs.phiRank());

  // The operators, applied to the columns of I.
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(k, k);
  Eigen::MatrixXd phi_pinv(k, k), ubar(n, k), t_phi(n, k);
  for (int j = 0; j < k; ++j) {
    Eigen::VectorXd col(k);
    cs.applyPhiPinv(I.col(j), col);
    phi_pinv.col(j) = col;
    Eigen::VectorXd e = I.col(j);
    cs.project(e);
    Eigen::VectorXd q(n);
    cs.lift(e, q);
    ubar.col(j) = q;
    cs.accelerationOfTorque(I.col(j), q);
    t_phi.col(j) = q;
  }
  // The task inertia of a Jacobian (a random one, 7 rows): J* Φ J*ᵀ with J* = J Ū.
  {
    std::srand(5);
    Eigen::MatrixXd J = Eigen::MatrixXd::Random(7, n);
    // Rows that end early, as a pelvis or a leg row does (Y's columns then end there too).
    J.row(1).tail(n - 6).setZero();
    J.row(4).tail(n - 12).setZero();
    Eigen::MatrixXd Y(n, 7), W(cs.rows() + 6, 7), LstarInv(7, 7);
    Eigen::VectorXi extent(7);
    cs.taskInverseInertia(J, Y, W, extent, LstarInv);
    const Eigen::MatrixXd Jstar = J * Ubar;
    const Eigen::MatrixXd expected = Jstar * Phi * Jstar.transpose();
    const Eigen::MatrixXd lower = LstarInv.triangularView<Eigen::Lower>();
    EXPECT_LT((lower - Eigen::MatrixXd(expected.triangularView<Eigen::Lower>())).norm(), 1e-9 * expected.norm());
    EXPECT_EQ(LstarInv.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().norm(), 0.0);
    // The task acceleration of a torque from the same Y and W: J A⁻¹N_cᵀSᵀ τ.
    const Eigen::VectorXd tau = Eigen::VectorXd::Random(k);
    Eigen::VectorXd xdd(7);
    cs.taskAccelerationOfTorque(Y, W, tau, xdd);
    const Eigen::VectorXd xdd_dense = J * (AinvNcT.rightCols(k) * tau);
    EXPECT_LT((xdd - xdd_dense).norm(), 1e-9 * xdd_dense.norm());
  }
  EXPECT_LT((phi_pinv - PhiPinv).norm(), 1e-9 * PhiPinv.norm());
  EXPECT_LT((ubar - Ubar).norm(), 1e-9 * Ubar.norm());
  // A⁻¹N_cᵀSᵀ = T Φ, and its actuated rows are Φ.
  EXPECT_LT((t_phi - AinvNcT.rightCols(k)).norm(), 1e-9 * AinvNcT.norm());
  EXPECT_LT((t_phi.bottomRows(k) - Phi).norm(), 1e-9 * Phi.norm());

  // J Ū = (J T) P for a Jacobian (here a random one).
  std::srand(3);
  const Eigen::MatrixXd J = Eigen::MatrixXd::Random(5, n);
  Eigen::MatrixXd JT(5, k);
  cs.reduce(J, JT);
  Eigen::MatrixXd JstarT = JT.transpose();
  cs.project(JstarT);
  EXPECT_LT((JstarT.transpose() - J * Ubar).norm(), 1e-9 * (J * Ubar).norm());
}

TEST_P(ContactSpaceOperators, EqualDenseDefinitions) {
  HumanFixture f;
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  const experiment::WalkFrames frames = experiment::walkFrames(m);
  std::array<int, 2> foot_of_contact{};
  wbc::ContactSpace cs(view, wbc::contactsInRowOrder(test::contactSetNamed(frames, GetParam()), foot_of_contact));
  ASSERT_TRUE(cs.compute());
  expectDenseDefinitions(view, cs);
}

// Two heel edges on one line (standing symmetric, feet side by side): the second heel's normal
// force cannot hold the roll about the first edge, so the chosen rows give way to the general
// path's QR, and the operators still equal the dense definitions.
TEST(ContactSpaceInvariants, HeelEdgesOnOneLineTakeTheGeneralPath) {
  HumanFixture f(1, 0.0, 0.3);
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  const experiment::WalkFrames frames = experiment::walkFrames(m);
  const Eigen::Vector3d d_W_heels = view.p_W_site(frames.heel_site[0]) - view.p_W_site(frames.heel_site[1]);
  ASSERT_LT(std::hypot(d_W_heels.x(), d_W_heels.z()), 1e-9) << "the heels should lie on one lateral line";
  wbc::ContactSpace cs(view, {{wbc::ContactType::Line5, frames.heel_site[0]}, {wbc::ContactType::Line5, frames.heel_site[1]}});
  ASSERT_TRUE(cs.compute());
  EXPECT_FALSE(cs.fastPath());
  expectDenseDefinitions(view, cs);
}

// A contact set of other than one or two contacts, or with a None contact, is a programming error
// (std::logic_error), not bad input (std::invalid_argument, which the command line reports as a
// usage error).
TEST(ContactSpaceInvariants, ContactCountOtherThanOneOrTwoIsALogicError) {
  HumanFixture f;
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  const int sole_l = mj_name2id(m, mjOBJ_SITE, model::names::kSoleSiteL);
  const int sole_r = mj_name2id(m, mjOBJ_SITE, model::names::kSoleSiteR);
  const wbc::Contact flat_l{wbc::ContactType::Sole6, sole_l}, flat_r{wbc::ContactType::Sole6, sole_r};
  const std::vector<std::vector<wbc::Contact>> bad{{}, {flat_l, flat_r, flat_l}, {wbc::Contact{}}};
  for (const std::vector<wbc::Contact>& contacts : bad) {
    try {
      wbc::ContactSpace cs(view, contacts);
      ADD_FAILURE() << contacts.size() << " contacts accepted";
    } catch (const std::invalid_argument& e) {
      ADD_FAILURE() << "invalid_argument for " << contacts.size() << " contacts: " << e.what();
    } catch (const std::logic_error& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.find("1 or 2 contacts") != std::string::npos || what.find("None") != std::string::npos)
          << what;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ContactSets, ContactSpaceOperators, ::testing::ValuesIn(test::kAllContactSets),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace armswing
