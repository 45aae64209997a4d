// The contact space of paper §3.1 / controller-math.md §1 for one fixed set of feet in contact:
// J_c, Λ_c, J̄_c, the constrained drift, Φ = S A⁻¹ N_cᵀ Sᵀ and its (pseudo-)inverse.
// Sized once for its contact count; compute() does not allocate. n = nv, k = nu.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <vector>

#include "robot/robot_view.hpp"

namespace armswing::wbc {

// Contact-space quantities for one contact set (one or two feet, 6 rows each).
class ContactSpace {
 public:
  // `contact_sites`: the sole site of each foot in contact (1 or 2); rows are [lin; ang] per site.
  ContactSpace(const robot::RobotView& robot, std::vector<int> contact_sites);

  // Recomputes everything for the robot's current state. Returns false if Λ_c⁻¹ or Φ is
  // numerically singular beyond the documented tolerance (see conditionTolerance()).
  bool compute();

  // Rows c = 6 × feet.
  int rows() const { return c_; }
  // Sites in contact, in row order.
  const std::vector<int>& sites() const { return sites_; }

  // Contact Jacobian J_c, W, c×n: per foot [linear at sole; angular].
  const Eigen::MatrixXd& Jc() const { return Jc_; }
  // J̇_c q̇, c.
  const Eigen::VectorXd& JcDotQdot() const { return JcDotQdot_; }
  // A⁻¹ J_cᵀ, n×c.
  const Eigen::MatrixXd& AinvJcT() const { return AinvJcT_; }
  // J̄_cᵀ = Λ_c J_c A⁻¹, c×n.
  const Eigen::MatrixXd& JbarcT() const { return JbarcT_; }
  // A⁻¹ N_cᵀ, n×n (symmetric).
  const Eigen::MatrixXd& AinvNcT() const { return AinvNcT_; }
  // Φ = S A⁻¹ N_cᵀ Sᵀ, k×k.
  const Eigen::MatrixXd& Phi() const { return Phi_; }
  // Φ⁺ (inverse in single support, pseudo-inverse in double support), k×k.
  const Eigen::MatrixXd& PhiPinv() const { return PhiPinv_; }
  // Ū = A⁻¹ N_cᵀ Sᵀ Φ⁺, n×k.
  const Eigen::MatrixXd& Ubar() const { return Ubar_; }
  // Constrained drift q̈₀ = −A⁻¹N_cᵀ(b+g) − J̄_c J̇_c q̇: the acceleration at τ = 0, n.
  const Eigen::VectorXd& qddDrift() const { return qddDrift_; }
  // Predicted contact wrench at τ = 0: λ₀ = J̄_cᵀ(b+g) − Λ_c J̇_c q̇, c.
  const Eigen::VectorXd& lambdaDrift() const { return lambdaDrift_; }
  // Rank of Φ found by the last compute().
  int phiRank() const { return phi_rank_; }
  // Eigenvalues of Φ below this fraction of the largest count as zero (double support).
  static constexpr double conditionTolerance() { return 1e-9; }

 private:
  const robot::RobotView& robot_;
  std::vector<int> sites_;
  int n_, k_, c_;
  Eigen::MatrixXd Jc_, JcT_, AinvJcT_, JbarcT_, Ainv_, AinvNcT_, Phi_, PhiPinv_, Ubar_, LcInv_;
  Eigen::MatrixXd eye_n_, tmp_kk_;
  Eigen::VectorXd JcDotQdot_, qddDrift_, lambdaDrift_, tmp_c_, inv_eval_;
  Eigen::LLT<Eigen::MatrixXd> llt_c_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_phi_;
  int phi_rank_ = 0;
};

}  // namespace armswing::wbc
