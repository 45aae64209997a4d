#include "wbc/contact_space.hpp"

#include <stdexcept>

namespace armswing::wbc {

namespace {

// Rows of contacts, and the first row of each.
int totalRows(const std::vector<Contact>& contacts) {
  int c = 0;
  for (const Contact& ct : contacts) c += contactRows(ct.type);
  return c;
}

// Appends to `cols` the actuated indices (dof − 6) of the dofs of the bodies from `site`'s body up
// to the base: the only columns where mj_jac's Jacobian of that site is not exactly zero.
void appendLegColumns(const mjModel* m, int site, std::vector<int>& cols) {
  for (int b = m->site_bodyid[site]; b > 0; b = m->body_parentid[b]) {
    for (int j = 0; j < m->body_dofnum[b]; ++j) {
      if (m->body_dofadr[b] + j >= 6) cols.push_back(m->body_dofadr[b] + j - 6);
    }
  }
}

// x ← (I − M Mᵀ) x for M (k×d, d ≤ kMaxContactRows) with orthonormal columns: P x with M = Cnᵀ,
// Π x with M = Wn.
template <typename Basis>
void removeSpan(const Basis& M, Eigen::Ref<Eigen::VectorXd> x) {
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxContactRows, 1> t = M.transpose() * x;
  x.noalias() -= M * t;
}

}  // namespace

ContactSpace::ContactSpace(const robot::RobotView& robot, std::vector<Contact> contacts)
    : robot_(robot),
      contacts_(std::move(contacts)),
      n_(robot.nv()),
      k_(robot.nu()),
      c_(totalRows(contacts_)),
      fast_(!contacts_.empty() && contacts_[0].type == ContactType::Sole6),
      Jc_(c_, n_),
      JcT_(n_, c_),
      X_(n_, c_),
      LcInv_(c_, c_),
      J6_(6, n_),
      JcDotQdot_(c_),
      qddDrift_(n_),
      lambdaDrift_(c_),
      xb_(n_),
      llt_c_(c_),
      tmp_n_(n_),
      tmp_n2_(n_),
      tmp_c_(c_),
      H_(k_, k_),
      llt_H_(k_),
      tmp_k_(k_) {
  if (contacts_.empty() || contacts_.size() > 2) throw std::logic_error("ContactSpace: 1 or 2 contacts");
  for (const Contact& ct : contacts_) {
    if (ct.type == ContactType::None) throw std::logic_error("ContactSpace: a contact of type None");
  }
  if (n_ != k_ + 6) throw std::logic_error("ContactSpace: expects a free-floating base (nv = nu + 6)");
  int row = 0;
  for (const Contact& ct : contacts_) offset_.push_back(row), row += contactRows(ct.type);
  // B₀'s columns: the first foot's leg (fast path: B depends on the first contact alone), or the
  // legs of every contact (general path; two contacts are on two feet, so their legs are apart).
  const mjModel* m = robot.model();
  for (size_t i = 0; i < (fast_ ? 1 : contacts_.size()); ++i) appendLegColumns(m, contacts_[i].site, leg_);
  if (fast_) {
    d_ = c_ - 6;
  } else {
    Et_.resize(k_, 6);
    Nt_.resize(6, 6);
    JNt_.resize(n_, 6);
  }
  const int s = static_cast<int>(leg_.size());
  B_.resize(6, s);
  Jleg_.resize(c_, s);
  AbbB_.resize(6, s);
  AabB_.resize(k_, s);
  BtAbbB_.resize(s, s);
  // C and W have at most c rows / columns (fast path: exactly d = c − 6).
  const int d_max = fast_ ? d_ : c_;
  C_.resize(d_max, k_);
  CnT_.resize(k_, d_max);
  Wn_.resize(k_, d_max);
  Zint_.resize(c_, d_max);
  Zint_.setZero();
}

bool ContactSpace::compute() {
  const double tol = conditionTolerance();
  for (size_t i = 0; i < contacts_.size(); ++i) {
    const int rows = contactRows(contacts_[i].type);
    contactJacobian(robot_, contacts_[i], J6_, Jc_.middleRows(offset_[i], rows), JcDotQdot_.segment(offset_[i], rows));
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

  if (!(fast_ ? computeFastBase() : computeGeneralBase())) return false;
  if (!computeH()) return false;
  phi_rank_ = k_ - d_;
  return d_ == 0 || orthonormalizeConstraints();
}

bool ContactSpace::computeFastBase() {
  // T = [B; I] with B = −J_c1,base⁻¹ J_c1,act, on the leg columns.
  const int s = static_cast<int>(leg_.size());
  lu_base_.compute(Jc_.topLeftCorner<6, 6>());
  if (!(lu_base_.rcond() >= conditionTolerance())) return false;
  for (int a = 0; a < s; ++a) Jleg_.col(a).head<6>() = Jc_.col(6 + leg_[a]).head<6>();
  B_ = lu_base_.solve(Jleg_.topRows<6>());
  B_ *= -1.0;
  if (d_ == 0) return true;
  // Internal wrenches: the second contact's rows y are free; the first contact carries the
  // opposite of their wrench, moved rigidly to its site: [−f; −m − (p2 − p1) × f].
  const Contact& second = contacts_[1];
  const Eigen::Vector3d d21 = robot_.p_W_site(second.site) - robot_.p_W_site(contacts_[0].site);
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> expand = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>::Zero(6, d_);
  expand.topLeftCorner<3, 3>().setIdentity();
  if (second.type == ContactType::Sole6) {
    expand.bottomRightCorner<3, 3>().setIdentity();
  } else if (second.type == ContactType::Line5) {
    const Eigen::Matrix3d R = robot_.R_W_site(second.site);
    expand.block<3, 1>(3, 3) = R.col(0);
    expand.block<3, 1>(3, 4) = R.col(2);
  }
  for (int j = 0; j < d_; ++j) {
    const Eigen::Vector3d f = expand.block<3, 1>(0, j), m = expand.block<3, 1>(3, j);
    Zint_.block<3, 1>(0, j) = -f;
    Zint_.block<3, 1>(3, j) = -m - d21.cross(f);
  }
  Zint_.block(6, 0, d_, d_).setIdentity();
  // C = J_c2 T.
  reduce(Jc_.bottomRows(d_), C_);
  return true;
}

bool ContactSpace::computeGeneralBase() {
  // J_b = J_c,base (c×6) of rank r: J_b⁺ (6×c), N_b (6×(6−r), its null space) and, for rows left
  // over (d = c − r > 0), U⊥ (c×d, its left null space). Full row rank (c ≤ 6): a Householder QR of
  // J_bᵀ = Q R, J_b⁺ = Q_c R⁻ᵀ, N_b = the last 6 − c columns of Q. Full column rank (c > 6): of
  // J_b = Q R, J_b⁺ = R⁻¹ Q_6ᵀ, U⊥ = the last c − 6 columns of Q. Otherwise (a rank the QR's pivots
  // do not show as full) the SVD: J_b⁺ = V_r Σ_r⁻¹ U_rᵀ, N_b = V_{r..5}, U⊥ = U_{r..c−1}.
  const double tol = conditionTolerance();
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxContactRows> pinv(6, c_);
  Eigen::Matrix<double, 6, 6> basis;  // N_b in its last 6 − r columns
  MatrixCC left(c_, c_);              // U⊥ in its last c − r columns
  int r = c_;
  bool full_rank = false;
  const auto fullPivots = [tol](const auto& qr, int n) {
    const auto diag = qr.matrixQR().diagonal().head(n).cwiseAbs();
    return diag.minCoeff() >= tol * diag.maxCoeff();
  };
  if (c_ <= 6) {
    qr_base_.compute(Jc_.leftCols<6>().transpose());
    full_rank = fullPivots(qr_base_, c_);
    if (full_rank) {
      basis = qr_base_.householderQ();
      pinv = basis.leftCols(c_);
      qr_base_.matrixQR().topLeftCorner(c_, c_).template triangularView<Eigen::Upper>().transpose().template solveInPlace<Eigen::OnTheRight>(pinv);
    }
  } else {
    qr_rows_.compute(Jc_.leftCols<6>());
    full_rank = fullPivots(qr_rows_, 6);
    if (full_rank) {
      r = 6;
      left = qr_rows_.householderQ();
      pinv = left.leftCols<6>().transpose();
      qr_rows_.matrixQR().topLeftCorner<6, 6>().template triangularView<Eigen::Upper>().solveInPlace(pinv);
    }
  }
  if (!full_rank) {
    svd_base_.compute(Jc_.leftCols<6>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const auto& sigma = svd_base_.singularValues();
    r = 0;
    while (r < sigma.size() && sigma[r] > tol * sigma[0]) ++r;
    basis = svd_base_.matrixV();
    left = svd_base_.matrixU();
    pinv.noalias() = basis.leftCols(r) * sigma.head(r).cwiseInverse().asDiagonal() * left.leftCols(r).transpose();
  }
  d_ = c_ - r;
  f_ = 6 - r;
  // B₀ = −J_b⁺ J_c,act on the legs' columns.
  const int s = static_cast<int>(leg_.size());
  for (int a = 0; a < s; ++a) Jleg_.col(a) = Jc_.col(6 + leg_[a]);
  B_.noalias() = -pinv * Jleg_;
  if (f_ > 0) {
    // The free base directions N_b, moved A-orthogonally out of T: E = A_ab N_b + B₀ᵀ A_bb N_b,
    // F = N_bᵀ A_bb N_b = L_F L_Fᵀ, Ẽ = E L_F⁻ᵀ, Ñ = N_b L_F⁻ᵀ.
    const Eigen::MatrixXd& A = robot_.A();
    const auto Nb = basis.rightCols(f_);
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> AbbN(6, f_);
    AbbN.noalias() = A.topLeftCorner<6, 6>() * Nb;
    auto E = Et_.leftCols(f_);
    E.noalias() = A.bottomLeftCorner(k_, 6) * Nb;
    for (int a = 0; a < s; ++a) E.row(leg_[a]).noalias() += B_.col(a).transpose() * AbbN;
    Matrix66 F(f_, f_);
    F.noalias() = Nb.transpose() * AbbN;
    const Eigen::LLT<Matrix66> llt_F(F);
    if (!wellConditioned(llt_F, tol)) return false;
    llt_F.matrixU().solveInPlace<Eigen::OnTheRight>(E);
    Nt_ = Nb;
    llt_F.matrixU().solveInPlace<Eigen::OnTheRight>(Nt_);
  }
  if (d_ == 0) return true;
  // C = U⊥ᵀ J_c,act; Z = U⊥.
  const auto U = left.rightCols(d_);
  C_.topRows(d_).noalias() = U.transpose() * Jc_.rightCols(k_);
  Zint_.leftCols(d_) = U;
  return true;
}

bool ContactSpace::computeH() {
  // H₀ = T₀ᵀAT₀ = A_aa + A_ab B₀ + B₀ᵀ A_ba + B₀ᵀ A_bb B₀, A_aa changed on the leg rows and columns
  // only; then H = H₀ − Ẽ Ẽᵀ where the contacts leave base directions free (general path).
  const int s = static_cast<int>(leg_.size());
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
  // One outer product per free direction: each is exactly symmetric, so H stays so.
  for (int l = 0; l < f_; ++l) H_.noalias() -= Et_.col(l) * Et_.col(l).transpose();
  llt_H_.compute(H_);
  return wellConditioned(llt_H_, conditionTolerance());
}

bool ContactSpace::orthonormalizeConstraints() {
  // C and W = L⁻¹Cᵀ, orthonormalized by their d×d Gram factors:
  // Cnᵀ = Cᵀ L_C⁻ᵀ with C Cᵀ = L_C L_Cᵀ, Wn = W L_W⁻ᵀ with WᵀW = L_W L_Wᵀ. (Cnᵀ as a k×d
  // right-hand solve: the left-hand one on the d×k C costs three times as many instructions.)
  const double tol = conditionTolerance();
  const auto C = C_.topRows(d_);
  auto CnT = CnT_.leftCols(d_);
  auto Wn = Wn_.leftCols(d_);
  Wn = C.transpose();
  llt_H_.matrixL().solveInPlace(Wn);
  MatrixCC M(d_, d_);
  M.noalias() = C * C.transpose();
  const Eigen::LLT<MatrixCC> llt_C(M);
  if (!wellConditioned(llt_C, tol)) return false;
  CnT = C.transpose();
  llt_C.matrixU().solveInPlace<Eigen::OnTheRight>(CnT);
  M.noalias() = Wn.transpose() * Wn;
  const Eigen::LLT<MatrixCC> llt_W(M);
  if (!wellConditioned(llt_W, tol)) return false;
  llt_W.matrixU().solveInPlace<Eigen::OnTheRight>(Wn);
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

void ContactSpace::wrenchFunctional(const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::Ref<Eigen::VectorXd> g) const {
  // wᵀ Λ_c J_c A⁻¹ Sᵀ = (A⁻¹ J_cᵀ Λ_c w)ᵀ on the actuated coordinates.
  tmp_c_ = w;
  llt_c_.solveInPlace(tmp_c_);
  tmp_n_.noalias() = JcT_ * tmp_c_;
  robot_.solveA(tmp_n2_, tmp_n_);
  g = tmp_n2_.tail(k_);
}

void ContactSpace::reduce(const Eigen::Ref<const Eigen::MatrixXd>& J, Eigen::Ref<Eigen::MatrixXd> JT) const {
  // J T = J_act + J_base B₀ (on the leg columns) − (J_base Ñ) Ẽᵀ.
  JT = J.rightCols(k_);
  for (size_t a = 0; a < leg_.size(); ++a) JT.col(leg_[a]).noalias() += J.leftCols<6>() * B_.col(a);
  if (f_ == 0) return;
  for (Eigen::Index r0 = 0; r0 < J.rows(); r0 += JNt_.rows()) {
    const Eigen::Index rows = std::min(JNt_.rows(), J.rows() - r0);
    auto JNt = JNt_.topLeftCorner(rows, f_);
    JNt.noalias() = J.middleRows(r0, rows).leftCols<6>() * Nt_;
    JT.middleRows(r0, rows).noalias() -= JNt * Et_.leftCols(f_).transpose();
  }
}

void ContactSpace::lift(const Eigen::Ref<const Eigen::VectorXd>& qa, Eigen::Ref<Eigen::VectorXd> q) const {
  q.tail(k_) = qa;
  q.head<6>().setZero();
  for (size_t a = 0; a < leg_.size(); ++a) q.head<6>() += B_.col(a) * qa[leg_[a]];
  if (f_ == 0) return;
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> e = Et_.leftCols(f_).transpose() * qa;
  q.head<6>().noalias() -= Nt_ * e;
}

void ContactSpace::project(Eigen::Ref<Eigen::MatrixXd> x) const {
  if (d_ == 0) return;
  for (Eigen::Index j = 0; j < x.cols(); ++j) removeSpan(CnT_.leftCols(d_), x.col(j));
}

void ContactSpace::applyPi(Eigen::Ref<Eigen::MatrixXd> X) const {
  for (Eigen::Index j = 0; j < X.cols(); ++j) applyPiVector(X.col(j));
}

void ContactSpace::applyPiVector(Eigen::Ref<Eigen::VectorXd> x) const {
  if (d_ == 0) return;
  removeSpan(Wn_.leftCols(d_), x);
}

void ContactSpace::applyPhiRootVector(Eigen::Ref<Eigen::VectorXd> x) const {
  llt_H_.matrixL().solveInPlace(x);
  applyPiVector(x);
}

void ContactSpace::applyPhiRootTVector(Eigen::Ref<Eigen::VectorXd> x) const {
  applyPiVector(x);
  llt_H_.matrixU().solveInPlace(x);
}

void ContactSpace::applyPhiRoot(Eigen::Ref<Eigen::MatrixXd> X) const {
  llt_H_.matrixL().solveInPlace(X);
  applyPi(X);
}

void ContactSpace::applyPhiRootT(Eigen::Ref<Eigen::MatrixXd> X) const {
  applyPi(X);
  llt_H_.matrixU().solveInPlace(X);
}

void ContactSpace::applyPhiRootRight(Eigen::Ref<Eigen::MatrixXd> Y, Eigen::Ref<Eigen::MatrixXd> scratch) const {
  llt_H_.matrixU().solveInPlace<Eigen::OnTheRight>(Y);
  if (d_ == 0) return;
  // Y ← Y Π = Y − (Y Wn) Wnᵀ, over Y's contiguous columns: T = Y Wn (rows×d), Y −= T Wnᵀ.
  const auto Wn = Wn_.leftCols(d_);
  auto T = scratch.leftCols(d_);
  T.noalias() = Y * Wn;
  Y.noalias() -= T * Wn.transpose();
}

void ContactSpace::applyPhiPinv(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const {
  tmp_k_ = x;
  project(tmp_k_);
  out.noalias() = H_ * tmp_k_;
  project(out);
}

}  // namespace armswing::wbc
