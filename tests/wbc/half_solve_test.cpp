// The robot view's half solve with MuJoCo's factor (RobotView::solveAHalf, which the contact space
// uses for Λ_c⁻¹, the drift and the predicted wrench) gives mj_solveM2's result bit for bit, on
// dense columns, on contact-Jacobian columns (zero off a leg and the base) and in place; its
// transposed half (RobotView::solveAHalfTransposed) completes it to mj_solveM's A⁻¹ y.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

#include "../support/human_fixture.hpp"
#include "robot/robot_view.hpp"

namespace armswing {
namespace {

TEST(HalfSolve, EqualsMujocoBitForBit) {
  test::HumanFixture f;
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  const int n = view.nv();
  // Columns: random dense, a sole site's Jacobian rows (sparse), and one with a single entry.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd Y(n, 8);
  for (int i = 0; i < n; ++i) Y(i, 0) = u(rng);
  Eigen::MatrixXd J(6, n);
  view.siteJacobian(mj_name2id(m, mjOBJ_SITE, model::names::kSoleSiteL), J);
  Y.middleCols(1, 6) = J.transpose();
  Y.col(7).setZero();
  Y(n - 1, 7) = 1.0;
  Eigen::MatrixXd X(n, 8), ref(n, 8);
  view.solveAHalf(X, Y);
  mjData* d = const_cast<mjData*>(view.data());
  mj_solveM2(view.model(), d, ref.data(), Y.data(), 8);
  for (int j = 0; j < 8; ++j) {
    for (int i = 0; i < n; ++i) EXPECT_EQ(X(i, j), ref(i, j)) << "row " << i << ", column " << j;
  }
  // In place, and column by column through a strided block.
  Eigen::MatrixXd Z = Y;
  view.solveAHalf(Z, Z);
  EXPECT_TRUE((Z.array() == ref.array()).all());
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(n + 3, 8);
  view.solveAHalf(W.topRows(n), Y);
  EXPECT_TRUE((W.topRows(n).array() == ref.array()).all());
}

// Sᵀ(S y) = A⁻¹ y with S = D^(-1/2) L⁻ᵀ (solveAHalf) and Sᵀ = L⁻¹ D^(-1/2) (solveAHalfTransposed):
// mj_solveM's result up to rounding (it divides by D once where the halves scale by D^(-1/2) twice).
TEST(HalfSolve, TransposedHalfCompletesTheSolve) {
  test::HumanFixture f;
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  const int n = view.nv();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) y[i] = u(rng);
  Eigen::VectorXd x(n), ref(n);
  view.solveAHalf(x, y);
  view.solveAHalfTransposed(x);
  mj_solveM(view.model(), const_cast<mjData*>(view.data()), ref.data(), y.data(), 1);
  EXPECT_LT((x - ref).norm(), 1e-12 * ref.norm());
  EXPECT_LT((view.A() * x - y).norm(), 1e-9 * y.norm());
}

}  // namespace
}  // namespace armswing
