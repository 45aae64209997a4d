// Allocation-free kernels for the controller's small dense matrices (a few tens of rows and
// columns): a Cholesky factor and a pivoted LDLT with their solves, and a product update. At these
// sizes Eigen's general routines (a blocked triangular solve through GEMM packing, a gemv per
// Cholesky column) cost several times their arithmetic; these are plain loops over contiguous
// memory. Column-major, double. Each equals the Eigen call it replaces up to rounding (the order
// of the sums differs); tests/wbc/small_dense_test.cpp checks them against Eigen.
#pragma once

#include <Eigen/Core>

namespace armswing::wbc {

// Cholesky factor A = L Lᵀ of a small symmetric positive definite matrix (n×n), unblocked,
// left-looking column by column. Sized once; compute() and the solves do not allocate.
class SmallCholesky {
 public:
  // A factor for n×n matrices (n ≥ 0).
  explicit SmallCholesky(int n = 0) : L_(n, n), temp_(n) {}

  // Factors the lower triangle of A (n×n; the strict upper triangle is not read). Returns false,
  // and pivotRatio() is 0, when a pivot is not positive or not finite.
  bool compute(const Eigen::Ref<const Eigen::MatrixXd>& A);
  // Size n.
  int size() const { return static_cast<int>(L_.rows()); }
  // L (n×n, lower triangular), formed on request (allocates; for tests).
  Eigen::MatrixXd matrixL() const { return L_.triangularView<Eigen::Lower>(); }
  // Smallest over largest pivot L_ii², dimensionless in [0, 1] (as choleskyPivotRatio of an
  // Eigen LLT); 0 if the last compute() failed.
  double pivotRatio() const { return ok_ ? ratio_ : 0.0; }

  // X ← L⁻¹ X (n×cols).
  void solveL(Eigen::Ref<Eigen::MatrixXd> X) const;
  // X ← L⁻ᵀ X (n×cols).
  void solveLT(Eigen::Ref<Eigen::MatrixXd> X) const;
  // X ← X L⁻ᵀ (rows×n): the transpose of solveL applied to Xᵀ.
  void solveLTRight(Eigen::Ref<Eigen::MatrixXd> X) const;

 private:
  // L (n×n, column-major; above its diagonal A's entries, unread); scratch row of L (n).
  Eigen::MatrixXd L_;
  Eigen::VectorXd temp_;
  bool ok_ = false;
  double ratio_ = 0.0;
};

// Cholesky with diagonal pivoting of a small symmetric matrix (n×n): Pᵀ A P = L D Lᵀ, L unit
// lower, the algorithm of Eigen's LDLT (left-looking; at step k the largest remaining |diagonal|
// of A, as permuted so far, goes first), so pivots, D and the pivot ratio are Eigen's up to
// rounding. Sized once; compute() and solveInPlace() do not allocate.
class SmallPivotedLdlt {
 public:
  // A factor for n×n matrices (n ≥ 0).
  explicit SmallPivotedLdlt(int n = 0) : LD_(n, n), d_(n), temp_(n), transpositions_(n) {}

  // Factors the lower triangle of A (n×n; the strict upper triangle is not read). Returns false
  // where Eigen's LDLT reports NumericalIssue (a zero pivot followed by a non-zero one).
  bool compute(const Eigen::Ref<const Eigen::MatrixXd>& A);
  // Size n.
  int size() const { return static_cast<int>(d_.size()); }
  // D (n), in pivot order.
  const Eigen::VectorXd& vectorD() const { return d_; }
  // max(min D, 0) / max D, dimensionless (as choleskyPivotRatio of an Eigen LDLT); 0 if the last
  // compute() failed or D is not finite.
  double pivotRatio() const;
  // x ← A⁻¹ x (n), with Eigen's treatment of zero pivots (their components set to zero).
  void solveInPlace(Eigen::Ref<Eigen::VectorXd> x) const;

 private:
  // L below the diagonal, D on it (column-major, lower triangle used).
  Eigen::MatrixXd LD_;
  Eigen::VectorXd d_, temp_;
  // Row k was swapped with row transpositions_[k] at step k.
  Eigen::VectorXi transpositions_;
  bool ok_ = false;
};

// Y ← Y + α X S (or, with transpose_S, Y + α X Sᵀ) for X (rows×p), S (p×q, or q×p), Y (rows×q),
// column-major; Y must not alias X or S. Four columns of X per pass over a column of Y.
void addProduct(Eigen::Ref<Eigen::MatrixXd> Y, const Eigen::Ref<const Eigen::MatrixXd>& X,
                const Eigen::Ref<const Eigen::MatrixXd>& S, bool transpose_S, double alpha);

}  // namespace armswing::wbc
