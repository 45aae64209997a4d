// The contact space of paper §3.1 / controller-math.md §1 for one fixed set of feet in contact:
// J_c, Λ_c, J̄_c, the constrained drift, and Φ = S A⁻¹ N_cᵀ Sᵀ with its (pseudo-)inverse, kept
// as factored operators in reduced coordinates (below) instead of dense matrices.
// Sized once for its contact count; compute() and the operators do not allocate. n = nv, k = nu.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <vector>

#include "robot/robot_view.hpp"

namespace armswing::wbc {

// Smallest over largest pivot of a Cholesky factorization of an SPD matrix, dimensionless in
// [0, 1]; 0 if the factorization failed or a pivot is not finite. Plain Cholesky (LLT): the
// pivots are L_ii². They lie inside the eigenvalue range, so the ratio is at least the matrix's
// reciprocal condition number, but without pivoting it can miss a near-singular matrix by many
// orders of magnitude (when the weak direction loads mostly on early rows).
template <typename MatrixType, int UpLo>
double choleskyPivotRatio(const Eigen::LLT<MatrixType, UpLo>& llt) {
  const auto d = llt.matrixLLT().diagonal();
  // (Eigen's LLT lets a NaN pivot through with Success, and minCoeff may skip NaNs.)
  if (llt.info() != Eigen::Success || !d.allFinite()) return 0.0;
  const double lo = d.minCoeff(), hi = d.maxCoeff();
  const double ratio = (lo / hi) * (lo / hi);
  return std::isfinite(ratio) ? ratio : 0.0;
}

// The same for Cholesky with diagonal pivoting (LDLT, pivots D_ii; a pivot ≤ 0 counts as zero):
// the largest remaining diagonal goes first, so a near-singular direction ends in the last pivots
// and the ratio tracks the reciprocal condition number (within a factor 1.3 on the task inertia).
template <typename MatrixType, int UpLo>
double choleskyPivotRatio(const Eigen::LDLT<MatrixType, UpLo>& ldlt) {
  const auto d = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !d.allFinite()) return 0.0;
  const double ratio = std::max(d.minCoeff(), 0.0) / d.maxCoeff();
  return std::isfinite(ratio) ? ratio : 0.0;
}

// True if the factorization succeeded and its smallest pivot is at least `tol` times its largest.
template <typename Decomposition>
bool wellConditioned(const Decomposition& dec, double tol) {
  return choleskyPivotRatio(dec) >= tol;
}

// Rows of a foot's 6-D contact wrench [f; m] (W, at its sole centre): the vertical force f_z and
// the vertical moment m_z.
inline constexpr int kWrenchRowForceZ = 2, kWrenchRowMomentZ = 5;

// Contact-space quantities for one contact set (one or two feet, 6 rows each).
//
// Reduced coordinates: the first foot's 6 constraints fix the floating base given the actuated
// velocities, q̇ = T q̇_a with T = [B; I] (n×k), B = −J_c1,base⁻¹ J_c1,act (6×k). B is zero
// outside the s columns of the first foot's leg (the joints between it and the base; s = 6 here),
// and is stored and applied as those columns only. Then
//   H = Tᵀ A T (k×k, SPD, = L Lᵀ)            actuated inertia with the first foot fixed,
//   C = J_c2 T (6×k, double support only)    the second foot's constraint on q̈_a,
//   P = I − C⁺C (k×k)                        projector onto the q̇_a that keep both feet fixed,
//   Φ = L⁻ᵀ Π L⁻¹, Π = I − W (WᵀW)⁻¹ Wᵀ, W = L⁻¹Cᵀ   (single support: Π = I, Φ = H⁻¹),
//   Φ⁺ = P H P,  Ū = A⁻¹N_cᵀSᵀΦ⁺ = T P,  A⁻¹N_cᵀSᵀ = T Φ.
// Why: with Z = T Q, Q (k×(k−6)) an orthonormal basis of null C (Q = I in single support), Z spans
// null J_c, so A⁻¹N_cᵀ = Z (ZᵀAZ)⁻¹ Zᵀ and, as S Z = Q, Φ = Q (QᵀHQ)⁻¹ Qᵀ, the H-constrained
// inverse of H on null C (= L⁻ᵀΠL⁻¹), whose pseudo-inverse is Q QᵀHQ Qᵀ = P H P. The dense
// definitions are checked against these in tests/wbc/contact_space_test.cpp.
class ContactSpace {
 public:
  // `contact_sites`: the sole site of each foot in contact (1 or 2); rows are [lin; ang] per site.
  // Throws std::logic_error for another count or a model without a free-floating base (nv ≠ nu + 6):
  // both are programming errors, not bad input.
  ContactSpace(const robot::RobotView& robot, std::vector<int> contact_sites);

  // Recomputes everything for the robot's current state. Returns false if Λ_c⁻¹, J_c1,base, H,
  // C Cᵀ or WᵀW is numerically singular beyond the documented tolerance (see conditionTolerance()).
  bool compute();

  // Rows c = 6 × feet.
  int rows() const { return c_; }
  // Sites in contact, in row order.
  const std::vector<int>& sites() const { return sites_; }

  // Contact Jacobian J_c, W, c×n: per foot [linear at sole; angular].
  const Eigen::MatrixXd& Jc() const { return Jc_; }
  // J̇_c q̇, c.
  const Eigen::VectorXd& JcDotQdot() const { return JcDotQdot_; }
  // J̄_cᵀ = Λ_c J_c A⁻¹, c×n, formed on request (allocates; for tests and diagnostics).
  Eigen::MatrixXd JbarcT() const;
  // λ = λ₀ − J̄_cᵀ Sᵀ τ: the predicted contact wrench (c) for joint torques τ (k), eq. 3.
  void wrench(const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> lambda) const;
  // g = row `row` of J̄_cᵀ Sᵀ (k), so that λ_row = λ₀,row − g·τ.
  void wrenchRow(int row, Eigen::Ref<Eigen::VectorXd> g) const;
  // Constrained drift q̈₀ = −A⁻¹N_cᵀ(b+g) − J̄_c J̇_c q̇ = A⁻¹(J_cᵀλ₀ − b − g): q̈ at τ = 0, n.
  const Eigen::VectorXd& qddDrift() const { return qddDrift_; }
  // Predicted contact wrench at τ = 0: λ₀ = J̄_cᵀ(b+g) − Λ_c J̇_c q̇, c.
  const Eigen::VectorXd& lambdaDrift() const { return lambdaDrift_; }
  // Rank of Φ found by the last compute(): k in single support, k − 6 in double support.
  int phiRank() const { return phi_rank_; }
  // Cholesky pivots (of Λ_c⁻¹, H, C Cᵀ and WᵀW) below this fraction of the largest pivot of the same
  // matrix count as zero, as does an LU reciprocal-condition estimate of J_c1,base below it;
  // compute() then fails. Pivots lie inside the eigenvalue range, so a failure means a condition
  // number above 1/conditionTolerance() (not every such matrix is caught).
  static constexpr double conditionTolerance() { return 1e-9; }

  // JT = J T (rows×k): a Jacobian J (rows×n) in actuated coordinates, first foot fixed.
  // J Ū = (J T) P.
  void reduce(const Eigen::Ref<const Eigen::MatrixXd>& J, Eigen::Ref<Eigen::MatrixXd> JT) const;
  // q̇ = T q̇_a: an actuated vector (k) lifted to all n coordinates.
  void lift(const Eigen::Ref<const Eigen::VectorXd>& qa, Eigen::Ref<Eigen::VectorXd> q) const;
  // x ← P x for each column of x (k×cols); identity in single support.
  void project(Eigen::Ref<Eigen::MatrixXd> x) const;
  // X ← R X with R = Π L⁻¹ (k×k), a square root of Φ: Φ = Rᵀ R, so Yᵀ Φ Y = (RY)ᵀ(RY).
  void applyPhiRoot(Eigen::Ref<Eigen::MatrixXd> X) const;
  // X ← Rᵀ X = L⁻ᵀ Π X; after applyPhiRoot, X holds Φ times the original X.
  void applyPhiRootT(Eigen::Ref<Eigen::MatrixXd> X) const;
  // out = Φ⁺ x = P H P x (k); x and out must not alias.
  void applyPhiPinv(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  // X ← Π X (k×cols).
  void applyPi(Eigen::Ref<Eigen::MatrixXd> X) const;

  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  const robot::RobotView& robot_;
  std::vector<int> sites_;
  int n_, k_, c_;
  // J_c (c×n), J_cᵀ and X = D^(-1/2) L⁻ᵀ J_cᵀ (n×c; Λ_c⁻¹ = XᵀX), Λ_c⁻¹ (c×c, lower).
  Eigen::MatrixXd Jc_, JcT_, X_, LcInv_;
  Eigen::VectorXd JcDotQdot_, qddDrift_, lambdaDrift_, xb_;
  Eigen::LLT<Eigen::MatrixXd> llt_c_;
  mutable Eigen::VectorXd tmp_n_, tmp_n2_, tmp_c_;
  // Actuated indices of the first foot's leg joints (the nonzero columns of J_c1,act), s.
  std::vector<int> leg_;
  // Reduced coordinates: B on the leg columns (6×s), H (k×k); double support: Cn (6×k) and
  // Wn (k×6) with orthonormal rows / columns spanning those of C and W, so P = I − CnᵀCn and
  // Π = I − Wn Wnᵀ. Scratch: J_c1 on the leg columns and A_bb B (6×s), A_ab B (k×s), BᵀA_bbB (s×s).
  Eigen::MatrixXd B_, H_, Cn_, Wn_, Jleg_, AbbB_, AabB_, BtAbbB_;
  Eigen::PartialPivLU<Matrix6d> lu_base_;
  Eigen::LLT<Eigen::MatrixXd> llt_H_;
  mutable Eigen::VectorXd tmp_k_;
  int phi_rank_ = 0;
};

}  // namespace armswing::wbc
