// The contact space of paper §3.1 / controller-math.md §1 for one fixed set of contacts:
// J_c, Λ_c, J̄_c, the constrained drift, and Φ = S A⁻¹ N_cᵀ Sᵀ with its (pseudo-)inverse, kept
// as factored operators in reduced coordinates (below) instead of dense matrices.
// Sized once for its contact set; compute() and the operators do not allocate. n = nv, k = nu.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <vector>

#include "robot/robot_view.hpp"
#include "wbc/contact.hpp"

namespace armswing::wbc {

// Smallest over largest pivot of a Cholesky factorization of an SPD matrix, dimensionless in
// [0, 1]; 0 if the factorization failed or a pivot is not finite. Plain Cholesky (LLT): the
// pivots are L_ii². They lie inside the eigenvalue range, so the ratio is at least the matrix's
// reciprocal condition number, but without pivoting it can miss a near-singular matrix by many
// orders of magnitude (when the weak direction loads mostly on early rows).
// The same from the factor's diagonal L_ii alone (a factorization that succeeded).
template <typename Diagonal>
double choleskyPivotRatioOfDiagonal(const Diagonal& d) {
  // (Eigen's LLT lets a NaN pivot through with Success, and minCoeff may skip NaNs.)
  if (!d.allFinite()) return 0.0;
  const double lo = d.minCoeff(), hi = d.maxCoeff();
  const double ratio = (lo / hi) * (lo / hi);
  return std::isfinite(ratio) ? ratio : 0.0;
}
template <typename MatrixType, int UpLo>
double choleskyPivotRatio(const Eigen::LLT<MatrixType, UpLo>& llt) {
  return llt.info() == Eigen::Success ? choleskyPivotRatioOfDiagonal(llt.matrixLLT().diagonal()) : 0.0;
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

// Most actuated columns a contact set's legs have (C's non-zero columns); the constructor checks it.
inline constexpr int kMaxLegColumns = 16;

// Contact-space quantities for one contact set (one or two contacts of any type, c rows).
//
// Φ, Λ* and N* are never formed or factored. A⁻¹N_cᵀ = A⁻¹ − A⁻¹J_cᵀΛ_cJ_cA⁻¹ = Sᵀ(I − XΛ_cXᵀ)S,
// with MuJoCo's factor A⁻¹ = SᵀS (S = D^(-1/2) L⁻ᵀ, robot::RobotView::solveAHalf) and X = S J_cᵀ
// (Λ_c⁻¹ = XᵀX, Cholesky-factored), gives every product with Φ = S_a A⁻¹N_cᵀ S_aᵀ (S_a: the
// actuated rows) and the torque's acceleration A⁻¹N_cᵀS_aᵀ τ. For the task inertia and Φ⁺:
// reduced coordinates q̇ = T q̇_a with T = [B; I] (n×k) span the velocities that keep the first
// contact's constraints or, when it leaves base directions free, complete them A-orthogonally.
// Then
//   H = Tᵀ A T (k×k, SPD; applied, never formed)   actuated inertia through T,
//   C (d×k)                                  the constraints left on q̈_a (d ≥ 0 rows),
//   P = I − C⁺C (k×k)                        projector onto the q̇_a that keep every contact,
//   Φ⁺ = P H P,  Ū = A⁻¹N_cᵀSᵀΦ⁺ = T P,  A⁻¹N_cᵀSᵀ = T Φ,
//   J* Φ J*ᵀ = J A⁻¹N_cᵀ Jᵀ − (J_b Ñ)(J_b Ñ)ᵀ     (J_b: J's base columns; Ñ below, f = 0 columns
//                                            unless the contacts leave base directions free).
// Fast path (first contact Sole6): B = −J_c1,base⁻¹ J_c1,act (6×k) is zero outside the s columns
// of the first foot's leg and is stored and applied as those columns only; C = J_c2 T.
// Chosen rows (first contact Line5, and a second contact): the same with the first contact's five
// rows and the second's normal force in place of the first sole's six (the force holds the roll
// about the edge), B on both legs' columns, C = J_r T for the rows r left and
// Z = [−J_s,base⁻ᵀ J_r,baseᵀ; I]; the general path when those six rows are ill-conditioned.
// General path (first contact Line5 or Point3): with J_b = J_c,base (c×6, rank r), its
// pseudo-inverse J_b⁺, N_b (6×(6−r), its null space) and U⊥ (c×(c−r), its left null space),
// B = B₀ − N_b F⁻¹ Eᵀ with B₀ = −J_b⁺J_c,act, F = N_bᵀA_bbN_b, E = (T₀ᵀ A)[N_b; 0] and
// T₀ = [B₀; I] (the base directions the contacts leave free, moved A-orthogonally out of T), and
// C = U⊥ᵀ J_c,act. B₀ is zero outside the s columns of the contacts' legs and is stored as those
// columns; the completion is kept as its factors Ñ = N_b L_F⁻ᵀ (6×f) and Ẽ = E L_F⁻ᵀ (k×f), f = 6 − r,
// F = L_F L_Fᵀ, so B = B₀ − Ñ Ẽᵀ and H = T₀ᵀAT₀ − Ẽ Ẽᵀ are applied, never formed densely.
// Why: with Q any basis of null C, Z = [T Q, [N_b; 0]] spans null J_c and ZᵀAZ is block-diagonal,
// so A⁻¹N_cᵀ = Z (ZᵀAZ)⁻¹ Zᵀ = T Φ Tᵀ + [Ñ; 0][Ñ; 0]ᵀ with Φ = Q (QᵀHQ)⁻¹ Qᵀ, the H-constrained
// inverse of H on null C, whose pseudo-inverse is P H P; J* = J T P and P Φ = Φ then give the task
// inertia above, and Tᵀ S_aᵀ = I gives T Φ = A⁻¹N_cᵀS_aᵀ. The dense definitions are checked against
// these in tests/wbc/contact_space_test.cpp.
class ContactSpace {
 public:
  // `contacts`: 1 or 2 contacts, none of type None, in row order (put a Sole6 first when there is
  // one: that selects the fast path). Throws std::logic_error for another count, a None contact or
  // a model without a free-floating base (nv ≠ nu + 6): programming errors, not bad input.
  ContactSpace(const robot::RobotView& robot, std::vector<Contact> contacts);

  // Recomputes everything for the robot's current state. Returns false if Λ_c⁻¹, J_c1,base (fast
  // path), F (general path) or C Cᵀ is numerically singular beyond the documented tolerance (see
  // conditionTolerance()).
  bool compute();

  // Rows c = Σ contactRows over the contacts.
  int rows() const { return c_; }
  // The contacts, in row order.
  const std::vector<Contact>& contacts() const { return contacts_; }
  // First row of contact i.
  int rowOffset(int i) const { return offset_[i]; }
  // True when the last compute() solved the base from six rows of J_c by LU (a Sole6 first, or a
  // Line5 and a second contact's normal force); false when it took the QR or SVD of J_c,base.
  bool fastPath() const { return fast_ || used_chosen_rows_; }

  // Contact Jacobian J_c, W, c×n: per contact its rows (see wbc/contact.hpp).
  const Eigen::MatrixXd& Jc() const { return Jc_; }
  // J̇_c q̇, c.
  const Eigen::VectorXd& JcDotQdot() const { return JcDotQdot_; }
  // J̄_cᵀ = Λ_c J_c A⁻¹, c×n, formed on request (allocates; for tests and diagnostics).
  Eigen::MatrixXd JbarcT() const;
  // λ = λ₀ − J̄_cᵀ Sᵀ τ: the predicted contact wrench (c) for joint torques τ (k), eq. 3.
  void wrench(const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> lambda) const;
  // g = wᵀ J̄_cᵀ Sᵀ (k) for row weights w (c), so that w·λ = w·λ₀ − g·τ.
  void wrenchFunctional(const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::Ref<Eigen::VectorXd> g) const;
  // Constrained drift q̈₀ = −A⁻¹N_cᵀ(b+g) − J̄_c J̇_c q̇ = A⁻¹(J_cᵀλ₀ − b − g): q̈ at τ = 0, n.
  const Eigen::VectorXd& qddDrift() const { return qddDrift_; }
  // Predicted contact wrench at τ = 0: λ₀ = J̄_cᵀ(b+g) − Λ_c J̇_c q̇, c.
  const Eigen::VectorXd& lambdaDrift() const { return lambdaDrift_; }
  // Rank of Φ found by the last compute(): k − d (k with one contact or none left on q̈_a).
  int phiRank() const { return k_ - d_; }
  // Internal wrenches Z (c×d): contact wrenches λ = Z y that balance on the base (J_c,baseᵀ Z = 0),
  // so τ = J_c,actᵀ Z y changes λ by −Z y and no acceleration. d = c − rank J_c,base (0: none).
  const Eigen::Ref<const Eigen::MatrixXd> internalWrenches() const { return Zint_.leftCols(d_); }
  // Cholesky pivots (of Λ_c⁻¹, F and C Cᵀ) below this fraction of the largest pivot of the same
  // matrix count as zero, as does an LU reciprocal-condition estimate of J_c1,base below it;
  // compute() then fails. Pivots lie inside the eigenvalue range, so a failure means a condition
  // number above 1/conditionTolerance() (not every such matrix is caught). Singular values of
  // J_c,base below it times the largest count as zero (the base directions the contacts leave free).
  static constexpr double conditionTolerance() { return 1e-9; }

  // JT = J T (rows×k): a Jacobian J (rows×n) in actuated coordinates. J Ū = (J T) P.
  void reduce(const Eigen::Ref<const Eigen::MatrixXd>& J, Eigen::Ref<Eigen::MatrixXd> JT) const;
  // q̇ = T q̇_a: an actuated vector (k) lifted to all n coordinates.
  void lift(const Eigen::Ref<const Eigen::VectorXd>& qa, Eigen::Ref<Eigen::VectorXd> q) const;
  // x ← P x for each column of x (k×cols); identity when d = 0.
  void project(Eigen::Ref<Eigen::MatrixXd> x) const;
  // q̈_τ = A⁻¹N_cᵀS_aᵀ τ = T Φ τ (n): the acceleration a joint torque τ (k) adds to the drift
  // (eq. 2), so J q̈_τ = J* Φ τ. Allocation-free.
  void accelerationOfTorque(const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> qdd) const;
  // Λ*⁻¹ = J* Φ J*ᵀ = J A⁻¹N_cᵀ Jᵀ − (J_b Ñ)(J_b Ñ)ᵀ (m×m, lower triangle; the upper is zeroed) for a
  // task Jacobian J (m×n). Also fills Y = S Jᵀ (n×m) and W ((rows() + 6)×m: Q_XᵀY = L_c⁻¹XᵀY in its first
  // rows()), which taskAccelerationOfTorque() reuses; `extent` (m) is scratch. Allocation-free.
  void taskInverseInertia(const Eigen::Ref<const Eigen::MatrixXd>& J, Eigen::Ref<Eigen::MatrixXd> Y,
                          Eigen::Ref<Eigen::MatrixXd> W, Eigen::Ref<Eigen::VectorXi> extent,
                          Eigen::Ref<Eigen::MatrixXd> LstarInv) const;
  // J* Φ τ = J A⁻¹N_cᵀS_aᵀ τ (m) for a torque τ (k), from Y and W of taskInverseInertia() in this
  // state: Yᵀs − W_cᵀ(Q_Xᵀs) with s = S [0; τ]. Allocation-free.
  void taskAccelerationOfTorque(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& W,
                                const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> xdd) const;
  // out = Φ⁺ x = P H P x (k), H = Tᵀ A T applied through the dense A; x and out must not alias.
  void applyPhiPinv(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  // Fast path: B from the first contact's 6×6 base block, C = J_c2 T, Z from the rigid transport
  // of the second contact's wrench to the first. False if J_c1,base is near-singular.
  bool computeFastBase();
  // B = −J_s,base⁻¹ J_s,act on the legs' columns, for six rows J_s (6×n) whose base block lu_base_
  // holds factored.
  void solveBaseOnLegs(const Eigen::Ref<const Eigen::MatrixXd>& J_s);
  // Chosen rows (a Line5 first, and a second contact): B from the first contact's rows and the
  // second's normal force, as the fast path from the first sole's six, C = J_r T from the rows left,
  // and Z. False (the general path then runs) if those six rows' base block has a reciprocal
  // condition below kChosenRowsConditionMin.
  bool computeChosenRowsBase();
  // General path: B₀, Ñ, Ẽ, C and Z from a QR or the SVD of the stacked base block. False if F is
  // near-singular.
  bool computeGeneralBase();
  // From C (d×k, in C_): Cnᵀ, the orthonormalized rows of C as columns. False if C Cᵀ is
  // near-singular.
  bool orthonormalizeConstraints();
  // tmp_n2_ = S [0; τ] (n) for a torque τ (k), S = D^(-1/2) L⁻ᵀ (MuJoCo's half solve).
  void halfSolveTorque(const Eigen::Ref<const Eigen::VectorXd>& tau) const;
  // out = Tᵀ w (k) for w (n).
  void liftTransposed(const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::Ref<Eigen::VectorXd> out) const;

  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  // Matrices of at most 12 rows and 6 or 12 columns, or at most 6×6, kept off the heap.
  using MatrixC6 = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxContactRows, 6>;
  using MatrixCC = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxContactRows, kMaxContactRows>;
  using Matrix66 = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  const robot::RobotView& robot_;
  std::vector<Contact> contacts_;
  std::vector<int> offset_;
  int n_, k_, c_;
  bool fast_;
  // A Line5 first and a second contact: the chosen rows are tried before the general path, and
  // whether the last compute() used them.
  bool rows_chosen_, used_chosen_rows_ = false;
  // Below this reciprocal condition (LU estimate) of the chosen rows' base block, the general path's
  // QR is taken instead: the second contact lies too near the first edge's line (dimensionless).
  static constexpr double kChosenRowsConditionMin = 1e-3;
  // The rows of J_c the chosen rows leave (d×n).
  Eigen::MatrixXd Jrest_;
  // J_c (c×n), J_cᵀ and X = D^(-1/2) L⁻ᵀ J_cᵀ (n×c; Λ_c⁻¹ = XᵀX = L_c L_cᵀ), Q_X = X L_c⁻ᵀ (n×c,
  // orthonormal columns; its first xrows_ rows), Λ_c⁻¹ (c×c, lower); J6: 6×n scratch.
  Eigen::MatrixXd Jc_, JcT_, X_, QX_, LcInv_, J6_;
  // Rows of X that can be non-zero: the base and every dof up to the contacts' legs' last.
  int xrows_ = 0;
  Eigen::VectorXd JcDotQdot_, qddDrift_, lambdaDrift_, xb_;
  Eigen::LLT<Eigen::MatrixXd> llt_c_;
  mutable Eigen::VectorXd tmp_n_, tmp_n2_, tmp_c_;
  // Actuated indices of the columns B₀ may fill, s: the first foot's leg joints (fast path), or the
  // legs of every contact (general path), each leg from its foot up.
  std::vector<int> leg_;
  // Reduced coordinates: B₀ on the leg columns (6×s), C (d×k). Scratch: J_c,act on the leg
  // columns (c×s).
  Eigen::MatrixXd B_, C_, Jleg_;
  // Actuated columns of every contact's leg (where C may be non-zero), s_c of them.
  std::vector<int> cand_;
  // C on those columns (d×s_c), and Cnᵀ there (s_c×d): orthonormal columns spanning those of Cᵀ,
  // which is zero off the legs, so P = I − Cnᵀ Cn.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxContactRows, kMaxLegColumns> Ccand_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLegColumns, kMaxContactRows> CnTcand_;
  // General path, base directions the contacts leave free (f of them): Ẽ (k×f, stored k×6) and
  // Ñ (6×f), and scratch for J_base Ñ in reduce() (n×6, taken in blocks of n rows).
  Eigen::MatrixXd Et_;
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> Nt_;
  mutable Eigen::MatrixXd JNt_;
  int f_ = 0;
  // Internal wrenches Z (c×d, stored c×12).
  MatrixCC Zint_;
  // General path: Householder QRs of J_bᵀ (one contact, c ≤ 6) and of J_b (c > 6), and the SVD of
  // J_b where their pivots do not show a full rank.
  Eigen::HouseholderQR<Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>> qr_base_{6, 6};
  Eigen::HouseholderQR<MatrixC6> qr_rows_{kMaxContactRows, 6};
  Eigen::JacobiSVD<MatrixC6, Eigen::ColPivHouseholderQRPreconditioner> svd_base_;
  Eigen::PartialPivLU<Matrix6d> lu_base_;
  // Chosen rows: the LU of their base block's transpose (for Z).
  Eigen::PartialPivLU<Matrix6d> lu_base_t_;
  mutable Eigen::VectorXd tmp_k_;
  // Rows d of C (constraints left on q̈_a).
  int d_ = 0;
};

}  // namespace armswing::wbc
