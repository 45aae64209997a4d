#include "wbc/contact_space.hpp"

#include <stdexcept>

namespace armswing::wbc {

ContactSpace::ContactSpace(const robot::RobotView& robot, std::vector<int> contact_sites)
    : robot_(robot),
      sites_(std::move(contact_sites)),
      n_(robot.nv()),
      k_(robot.nu()),
      c_(6 * static_cast<int>(sites_.size())),
      Jc_(c_, n_),
      JcT_(n_, c_),
      AinvJcT_(n_, c_),
      JbarcT_(c_, n_),
      Ainv_(n_, n_),
      AinvNcT_(n_, n_),
      Phi_(k_, k_),
      PhiPinv_(k_, k_),
      Ubar_(n_, k_),
      LcInv_(c_, c_),
      eye_n_(Eigen::MatrixXd::Identity(n_, n_)),
      tmp_kk_(k_, k_),
      JcDotQdot_(c_),
      qddDrift_(n_),
      lambdaDrift_(c_),
      tmp_c_(c_),
      inv_eval_(k_),
      llt_c_(c_),
      eig_phi_(k_) {
  if (sites_.empty() || sites_.size() > 2) throw std::invalid_argument("ContactSpace: 1 or 2 feet");
  if (n_ != k_ + 6) throw std::invalid_argument("ContactSpace: expects a free-floating base (nv = nu + 6)");
}

bool ContactSpace::compute() {
  for (size_t i = 0; i < sites_.size(); ++i) {
    robot_.siteJacobian(sites_[i], Jc_.middleRows(6 * i, 6));
    JcDotQdot_.segment<6>(6 * i) = robot_.siteBiasAcceleration(sites_[i]);
  }
  JcT_ = Jc_.transpose();
  robot_.solveA(AinvJcT_, JcT_);
  LcInv_.noalias() = Jc_ * AinvJcT_;
  llt_c_.compute(LcInv_);
  if (llt_c_.info() != Eigen::Success) return false;
  JbarcT_ = AinvJcT_.transpose();
  llt_c_.solveInPlace(JbarcT_);

  robot_.solveA(Ainv_, eye_n_);
  AinvNcT_ = Ainv_;
  AinvNcT_.noalias() -= AinvJcT_ * JbarcT_;
  Phi_ = AinvNcT_.bottomRightCorner(k_, k_);

  // Φ is symmetric PSD: full rank in single support, rank k − 6 in double support.
  eig_phi_.compute(Phi_);
  if (eig_phi_.info() != Eigen::Success) return false;
  const auto& evals = eig_phi_.eigenvalues();
  const double threshold = conditionTolerance() * evals.maxCoeff();
  phi_rank_ = 0;
  for (int i = 0; i < k_; ++i) {
    const bool keep = evals[i] > threshold;
    inv_eval_[i] = keep ? 1.0 / evals[i] : 0.0;
    phi_rank_ += keep ? 1 : 0;
  }
  const int expected_rank = k_ - (c_ - 6);
  if (phi_rank_ != expected_rank) return false;
  tmp_kk_.noalias() = eig_phi_.eigenvectors() * inv_eval_.asDiagonal();
  PhiPinv_.noalias() = tmp_kk_ * eig_phi_.eigenvectors().transpose();

  Ubar_.noalias() = AinvNcT_.rightCols(k_) * PhiPinv_;

  // Drift terms: q̈₀ = −A⁻¹N_cᵀ(b+g) − A⁻¹J_cᵀ Λ_c J̇_c q̇ and λ₀ = J̄_cᵀ(b+g) − Λ_c J̇_c q̇.
  tmp_c_ = JcDotQdot_;
  llt_c_.solveInPlace(tmp_c_);
  qddDrift_.noalias() = -AinvNcT_ * robot_.bias();
  qddDrift_.noalias() -= AinvJcT_ * tmp_c_;
  lambdaDrift_.noalias() = JbarcT_ * robot_.bias();
  lambdaDrift_ -= tmp_c_;
  return true;
}

}  // namespace armswing::wbc
