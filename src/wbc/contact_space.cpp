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
      X_(n_, c_),
      LcInv_(c_, c_),
      JcDotQdot_(c_),
      qddDrift_(n_),
      lambdaDrift_(c_),
      xb_(n_),
      llt_c_(c_),
      tmp_n_(n_),
      tmp_n2_(n_),
      tmp_c_(c_),
      H_(k_, k_),
      Cn_(6, k_),
      Wn_(k_, 6),
      llt_H_(k_),
      tmp_k_(k_) {
  if (sites_.empty() || sites_.size() > 2) throw std::logic_error("ContactSpace: 1 or 2 feet");
  if (n_ != k_ + 6) throw std::logic_error("ContactSpace: expects a free-floating base (nv = nu + 6)");
  // The first foot's leg: the dofs of the bodies from its site up to the base (mj_jac leaves every
  // other column of its Jacobian exactly zero).
  const mjModel* m = robot.model();
  for (int b = m->site_bodyid[sites_[0]]; b > 0; b = m->body_parentid[b]) {
    for (int j = 0; j < m->body_dofnum[b]; ++j) {
      if (m->body_dofadr[b] + j >= 6) leg_.push_back(m->body_dofadr[b] + j - 6);
    }
  }
  const int s = static_cast<int>(leg_.size());
  B_.resize(6, s);
  Jleg_.resize(6, s);
  AbbB_.resize(6, s);
  AabB_.resize(k_, s);
  BtAbbB_.resize(s, s);
}

bool ContactSpace::compute() {
  const double tol = conditionTolerance();
  for (size_t i = 0; i < sites_.size(); ++i) {
    robot_.siteJacobian(sites_[i], Jc_.middleRows(6 * i, 6));
    JcDotQdot_.segment<6>(6 * i) = robot_.siteBiasAcceleration(sites_[i]);
  }
  JcT_ = Jc_.transpose();
  robot_.solveAHalf(X_, JcT_);
  LcInv_.setZero();
  LcInv_.selfadjointView<Eigen::Lower>().rankUpdate(X_.transpose());
  llt_c_.compute(LcInv_);
  if (!wellConditioned(llt_c_, tol)) return false;

  // Drift: λ₀ = Λ_c (J_c A⁻¹(b+g) − J̇_c q̇), q̈₀ = A⁻¹(J_cᵀλ₀ − (b+g)).
  robot_.solveAHalf(xb_, robot_.bias());
  lambdaDrift_ = -JcDotQdot_;
  lambdaDrift_.noalias() += X_.transpose() * xb_;
  llt_c_.solveInPlace(lambdaDrift_);
  tmp_n_ = -robot_.bias();
  tmp_n_.noalias() += JcT_ * lambdaDrift_;
  robot_.solveA(qddDrift_, tmp_n_);

  // T = [B; I] with B = −J_c1,base⁻¹ J_c1,act, on the leg columns.
  const int s = static_cast<int>(leg_.size());
  lu_base_.compute(Jc_.topLeftCorner<6, 6>());
  if (!(lu_base_.rcond() >= tol)) return false;
  for (int a = 0; a < s; ++a) Jleg_.col(a) = Jc_.col(6 + leg_[a]).head<6>();
  B_ = lu_base_.solve(Jleg_);
  B_ *= -1.0;

  // H = TᵀAT = A_aa + A_ab B + Bᵀ A_ba + Bᵀ A_bb B: A_aa changed on the leg rows and columns only.
  const Eigen::MatrixXd& A = robot_.A();
  H_ = A.bottomRightCorner(k_, k_);
  AabB_.noalias() = A.bottomLeftCorner(k_, 6) * B_;
  AbbB_.noalias() = A.topLeftCorner<6, 6>() * B_;
  BtAbbB_.noalias() = B_.transpose() * AbbB_;
  for (int a = 0; a < s; ++a) {
    H_.col(leg_[a]) += AabB_.col(a);
    H_.row(leg_[a]) += AabB_.col(a).transpose();
    for (int b = 0; b < s; ++b) H_(leg_[a], leg_[b]) += BtAbbB_(a, b);
  }
  llt_H_.compute(H_);
  if (!wellConditioned(llt_H_, tol)) return false;
  phi_rank_ = k_;

  if (c_ == 12) {
    // Second foot: C = J_c2 T and W = L⁻¹Cᵀ, orthonormalized by their 6×6 Gram factors:
    // Cn = L_C⁻¹ C with C Cᵀ = L_C L_Cᵀ, Wn = W L_W⁻ᵀ with WᵀW = L_W L_Wᵀ.
    reduce(Jc_.bottomRows<6>(), Cn_);
    Wn_ = Cn_.transpose();
    llt_H_.matrixL().solveInPlace(Wn_);
    Matrix6d M;
    M.noalias() = Cn_ * Cn_.transpose();
    const Eigen::LLT<Matrix6d> llt_C(M);
    if (!wellConditioned(llt_C, tol)) return false;
    llt_C.matrixL().solveInPlace(Cn_);
    M.noalias() = Wn_.transpose() * Wn_;
    const Eigen::LLT<Matrix6d> llt_W(M);
    if (!wellConditioned(llt_W, tol)) return false;
    llt_W.matrixU().solveInPlace<Eigen::OnTheRight>(Wn_);
    phi_rank_ = k_ - 6;
  }
  return true;
}

Eigen::MatrixXd ContactSpace::JbarcT() const {
  Eigen::MatrixXd AinvJcT(n_, c_);
  robot_.solveA(AinvJcT, JcT_);
  Eigen::MatrixXd out = AinvJcT.transpose();
  llt_c_.solveInPlace(out);
  return out;
}

void ContactSpace::wrench(const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> lambda) const {
  tmp_n_.head<6>().setZero();
  tmp_n_.tail(k_) = tau;
  robot_.solveAHalf(tmp_n2_, tmp_n_);
  tmp_c_.noalias() = X_.transpose() * tmp_n2_;
  llt_c_.solveInPlace(tmp_c_);
  lambda = lambdaDrift_ - tmp_c_;
}

void ContactSpace::wrenchRow(int row, Eigen::Ref<Eigen::VectorXd> g) const {
  // Row `row` of Λ_c J_c A⁻¹ Sᵀ = (A⁻¹ J_cᵀ Λ_c e_row)ᵀ on the actuated coordinates.
  tmp_c_.setZero();
  tmp_c_[row] = 1.0;
  llt_c_.solveInPlace(tmp_c_);
  tmp_n_.noalias() = JcT_ * tmp_c_;
  robot_.solveA(tmp_n2_, tmp_n_);
  g = tmp_n2_.tail(k_);
}

void ContactSpace::reduce(const Eigen::Ref<const Eigen::MatrixXd>& J, Eigen::Ref<Eigen::MatrixXd> JT) const {
  JT = J.rightCols(k_);
  for (size_t a = 0; a < leg_.size(); ++a) JT.col(leg_[a]).noalias() += J.leftCols<6>() * B_.col(a);
}

void ContactSpace::lift(const Eigen::Ref<const Eigen::VectorXd>& qa, Eigen::Ref<Eigen::VectorXd> q) const {
  q.head<6>().setZero();
  for (size_t a = 0; a < leg_.size(); ++a) q.head<6>() += B_.col(a) * qa[leg_[a]];
  q.tail(k_) = qa;
}

void ContactSpace::project(Eigen::Ref<Eigen::MatrixXd> x) const {
  if (c_ == 6) return;
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const Eigen::Matrix<double, 6, 1> t = Cn_ * x.col(j);
    x.col(j).noalias() -= Cn_.transpose() * t;
  }
}

void ContactSpace::applyPi(Eigen::Ref<Eigen::MatrixXd> X) const {
  if (c_ == 6) return;
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    const Eigen::Matrix<double, 6, 1> t = Wn_.transpose() * X.col(j);
    X.col(j).noalias() -= Wn_ * t;
  }
}

void ContactSpace::applyPhiRoot(Eigen::Ref<Eigen::MatrixXd> X) const {
  llt_H_.matrixL().solveInPlace(X);
  applyPi(X);
}

void ContactSpace::applyPhiRootT(Eigen::Ref<Eigen::MatrixXd> X) const {
  applyPi(X);
  llt_H_.matrixU().solveInPlace(X);
}

void ContactSpace::applyPhiPinv(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const {
  tmp_k_ = x;
  project(tmp_k_);
  out.noalias() = H_ * tmp_k_;
  project(out);
}

}  // namespace armswing::wbc
