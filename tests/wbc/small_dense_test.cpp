// The small dense kernels (wbc/small_dense.hpp) against the Eigen routines they replace: the
// Cholesky factor and its three solves, the pivoted LDLT (D, solves, pivot ratio, a rank-deficient
// and a near-singular matrix), and the product update.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "wbc/contact_space.hpp"
#include "wbc/small_dense.hpp"

namespace armswing {
namespace {

// A random symmetric positive definite n×n matrix with eigenvalues in [1, 1 + n] (seeded).
Eigen::MatrixXd randomSpd(int n, unsigned seed) {
  std::srand(seed);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(Eigen::MatrixXd::Random(n, n)).householderQ();
  const Eigen::VectorXd ev = Eigen::VectorXd::LinSpaced(n, 1.0, 1.0 + n);
  return Q * ev.asDiagonal() * Q.transpose();
}

TEST(SmallCholesky, EqualsEigenLltAndItsSolves) {
  for (int n : {1, 2, 5, 26, 31}) {
    const Eigen::MatrixXd A = randomSpd(n, 7 + n);
    const Eigen::LLT<Eigen::MatrixXd> llt(A);
    wbc::SmallCholesky chol(n);
    ASSERT_TRUE(chol.compute(A));
    const Eigen::MatrixXd L_ref = llt.matrixL();
    EXPECT_LT((chol.matrixL() - L_ref).norm(), 1e-13 * L_ref.norm()) << n;
    EXPECT_NEAR(chol.pivotRatio(), wbc::choleskyPivotRatio(llt), 1e-13) << n;
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 4);
    Eigen::MatrixXd X = B;
    chol.solveL(X);
    EXPECT_LT((X - llt.matrixL().solve(B)).norm(), 1e-12 * X.norm()) << n;
    X = B;
    chol.solveLT(X);
    EXPECT_LT((X - llt.matrixU().solve(B)).norm(), 1e-12 * X.norm()) << n;
    Eigen::MatrixXd Y = B.transpose();
    chol.solveLTRight(Y);
    const Eigen::MatrixXd Y_ref = llt.matrixL().solve(B).transpose();
    EXPECT_LT((Y - Y_ref).norm(), 1e-12 * Y_ref.norm()) << n;
  }
}

TEST(SmallCholesky, FailsOnIndefiniteAndNonFinite) {
  Eigen::MatrixXd A = randomSpd(6, 3);
  A(4, 4) = -1.0;
  wbc::SmallCholesky chol(6);
  EXPECT_FALSE(chol.compute(A));
  EXPECT_EQ(chol.pivotRatio(), 0.0);
  A = randomSpd(6, 3);
  A(2, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(chol.compute(A));
  EXPECT_EQ(chol.pivotRatio(), 0.0);
}

TEST(SmallPivotedLdlt, EqualsEigenLdlt) {
  for (int n : {1, 3, 12, 20}) {
    Eigen::MatrixXd A = randomSpd(n, 11 + n);
    // Spread the diagonal so that the pivoting reorders.
    const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(n, 0.1, 10.0).reverse();
    A = s.asDiagonal() * A * s.asDiagonal();
    const Eigen::LDLT<Eigen::MatrixXd> ref(A);
    wbc::SmallPivotedLdlt ldlt(n);
    ASSERT_TRUE(ldlt.compute(A));
    EXPECT_LT((ldlt.vectorD() - ref.vectorD()).norm(), 1e-12 * ref.vectorD().norm()) << n;
    EXPECT_NEAR(ldlt.pivotRatio(), wbc::choleskyPivotRatio(ref), 1e-12) << n;
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    Eigen::VectorXd x = b;
    ldlt.solveInPlace(x);
    const Eigen::VectorXd x_ref = ref.solve(b);
    EXPECT_LT((x - x_ref).norm(), 1e-11 * x_ref.norm()) << n;
  }
}

TEST(SmallPivotedLdlt, PivotRatioOfNearSingularAndRankDeficient) {
  // A Gram matrix with one direction at 1e-12 of the others: the ratio tracks it, as Eigen's.
  std::srand(4);
  Eigen::MatrixXd V = Eigen::MatrixXd::Random(8, 8);
  Eigen::VectorXd ev = Eigen::VectorXd::Ones(8);
  ev[5] = 1e-12;
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(V).householderQ();
  const Eigen::MatrixXd A = Q * ev.asDiagonal() * Q.transpose();
  const Eigen::LDLT<Eigen::MatrixXd> ref(A);
  wbc::SmallPivotedLdlt ldlt(8);
  ldlt.compute(A);
  EXPECT_NEAR(ldlt.pivotRatio() / wbc::choleskyPivotRatio(ref), 1.0, 0.1);
  EXPECT_LT(ldlt.pivotRatio(), 1e-9);
  // Rank-deficient (a zero row and column): D has a zero and the ratio is 0, as Eigen's.
  Eigen::MatrixXd Z = randomSpd(5, 9);
  Z.row(2).setZero();
  Z.col(2).setZero();
  const Eigen::LDLT<Eigen::MatrixXd> ref_z(Z);
  ldlt = wbc::SmallPivotedLdlt(5);
  ldlt.compute(Z);
  EXPECT_EQ(ldlt.pivotRatio(), 0.0);
  EXPECT_EQ(wbc::choleskyPivotRatio(ref_z), 0.0);
}

TEST(AddProduct, EqualsDenseProduct) {
  std::srand(8);
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(9, 7), S = Eigen::MatrixXd::Random(7, 5);
  const Eigen::MatrixXd Y0 = Eigen::MatrixXd::Random(9, 5);
  Eigen::MatrixXd Y = Y0;
  wbc::addProduct(Y, X, S, false, -2.0);
  EXPECT_LT((Y - (Y0 - 2.0 * X * S)).norm(), 1e-13 * Y.norm());
  const Eigen::MatrixXd St = S.transpose();
  Y = Y0;
  wbc::addProduct(Y, X, St, true, 1.0);
  EXPECT_LT((Y - (Y0 + X * S)).norm(), 1e-13 * Y.norm());
}

}  // namespace
}  // namespace armswing
