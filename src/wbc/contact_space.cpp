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

}  // namespace

ContactSpace::ContactSpace(const robot::RobotView& robot, std::vector<Contact> contacts)
    : robot_(robot),
      contacts_(std::move(contacts)),
      n_(robot.nv()),
      k_(robot.nu()),
      c_(totalRows(contacts_)),
      fast_(!contacts_.empty() && contacts_[0].type == ContactType::Sole6),
      rows_chosen_(contacts_.size() == 2 && contacts_[0].type == ContactType::Line5),
      Jc_(c_, n_),
      JcT_(n_, c_),
      X_(n_, c_),
      QX_(n_, c_),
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
  // The columns C may fill: every contact's leg (fast path: B₀'s leg and the second contact's).
  appendLegColumns(m, contacts_.back().site, cand_);
  if (contacts_.size() == 2) appendLegColumns(m, contacts_[0].site, cand_);
  if (static_cast<int>(cand_.size()) > kMaxLegColumns) throw std::logic_error("ContactSpace: legs with too many joints");
  xrows_ = 6;
  for (int a : cand_) xrows_ = std::max(xrows_, 6 + a + 1);
  if (fast_) {
    d_ = c_ - 6;
  } else {
    if (rows_chosen_) Jrest_.resize(c_ - 6, n_);
    Et_.resize(k_, 6);
    Nt_.resize(6, 6);
    JNt_.resize(n_, 6);
  }
  const int s = static_cast<int>(leg_.size());
  B_.resize(6, s);
  Jleg_.resize(c_, s);
  // C has at most c rows (fast path: exactly d = c − 6).
  const int d_max = fast_ ? d_ : c_;
  C_.setZero(d_max, k_);  // the general path writes C on the legs' columns only
  Zint_.resize(c_, d_max);
  Zint_.setZero();
  Ccand_.resize(std::min(d_max, kMaxContactRows), static_cast<int>(cand_.size()));
  CnTcand_.resize(static_cast<int>(cand_.size()), Ccand_.rows());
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
  // X's rows past the contacts' legs are exactly zero (L⁻ᵀ moves a leg's entries to its
  // ancestors only): Λ_c⁻¹ and the products with X use its first xrows_ rows.
  const auto X = X_.topRows(xrows_);
  LcInv_.selfadjointView<Eigen::Lower>().rankUpdate(X.transpose());
  llt_c_.compute(LcInv_);
  if (!wellConditioned(llt_c_, tol)) return false;
  // Q_X = X L_c⁻ᵀ: orthonormal columns spanning X's, so X Λ_c Xᵀ = Q_X Q_Xᵀ.
  auto QX = QX_.topRows(xrows_);
  QX = X;
  llt_c_.matrixU().solveInPlace<Eigen::OnTheRight>(QX);

  // Drift: λ₀ = Λ_c (J_c A⁻¹(b+g) − J̇_c q̇), q̈₀ = A⁻¹(J_cᵀλ₀ − (b+g)).
  robot_.solveAHalf(xb_, robot_.bias());
  lambdaDrift_ = -JcDotQdot_;
  lambdaDrift_.noalias() += X.transpose() * xb_.head(xrows_);
  llt_c_.solveInPlace(lambdaDrift_);
  // A⁻¹ = SᵀS with S = D^(-1/2) L⁻ᵀ (X = S J_cᵀ, xb = S (b+g)): q̈₀ = Sᵀ(X λ₀ − xb).
  qddDrift_ = -xb_;
  qddDrift_.head(xrows_).noalias() += X * lambdaDrift_;
  robot_.solveAHalfTransposed(qddDrift_);

  const bool base_ok = fast_ ? computeFastBase() : (rows_chosen_ && computeChosenRowsBase()) || computeGeneralBase();
  if (!base_ok) return false;
  return d_ == 0 || orthonormalizeConstraints();
}

bool ContactSpace::computeFastBase() {
  // T = [B; I] with B = −J_c1,base⁻¹ J_c1,act, on the leg columns.
  lu_base_.compute(Jc_.topLeftCorner<6, 6>());
  if (!(lu_base_.rcond() >= conditionTolerance())) return false;
  solveBaseOnLegs(Jc_.topRows<6>());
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

void ContactSpace::solveBaseOnLegs(const Eigen::Ref<const Eigen::MatrixXd>& J_s) {
  // Column by column: a 6-vector solve is unrolled, a 6×s one takes Eigen's blocked matrix solve.
  for (size_t a = 0; a < leg_.size(); ++a) {
    const Eigen::Matrix<double, 6, 1> Jcol = J_s.col(6 + leg_[a]);
    B_.col(a).noalias() = -lu_base_.solve(Jcol);
  }
}

bool ContactSpace::computeChosenRowsBase() {
  // The first contact's rows and the second's normal force (its row kWrenchRowForceZ): J_s (6×n).
  // A normal force away from the first edge's line holds the rotation about that line, which the
  // edge leaves free. T = [B; I] with B = −J_s,base⁻¹ J_s,act on the legs' columns, C = J_r T for
  // the d = c − 6 rows r left, and Z = [−J_s,base⁻ᵀ J_r,baseᵀ; I] (in those rows' places).
  const int first = contactRows(contacts_[0].type), fz = offset_[1] + kWrenchRowForceZ;
  J6_.topRows(first) = Jc_.topRows(first);
  J6_.row(first) = Jc_.row(fz);
  lu_base_.compute(J6_.leftCols<6>());
  used_chosen_rows_ = lu_base_.rcond() >= kChosenRowsConditionMin;
  if (!used_chosen_rows_) return false;
  solveBaseOnLegs(J6_);
  f_ = 0;
  d_ = c_ - 6;
  lu_base_t_.compute(J6_.leftCols<6>().transpose());
  Zint_.leftCols(d_).setZero();
  for (int j = 0, row = first; j < d_; ++j, ++row) {
    if (row == fz) ++row;
    Jrest_.row(j) = Jc_.row(row);
    const Eigen::Matrix<double, 6, 1> Jb = Jc_.row(row).head<6>().transpose();
    const Eigen::Matrix<double, 6, 1> z = -lu_base_t_.solve(Jb);
    Zint_.col(j).head(first) = z.head(first);
    Zint_(fz, j) = z[first];
    Zint_(row, j) = 1.0;
  }
  reduce(Jrest_.topRows(d_), C_.topRows(d_));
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
    for (int l = 0; l < f_; ++l) E.col(l).noalias() = A.bottomLeftCorner(k_, 6) * Nb.col(l);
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
  // C = U⊥ᵀ J_c,act, on the legs' columns (J_c,act is zero elsewhere, and so C stays); Z = U⊥.
  const auto U = left.rightCols(d_);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxContactRows, kMaxLegColumns> Cleg(d_, s);
  Cleg.noalias() = U.transpose() * Jleg_;
  for (int a = 0; a < s; ++a) C_.col(leg_[a]).head(d_) = Cleg.col(a);
  Zint_.leftCols(d_) = U;
  return true;
}

bool ContactSpace::orthonormalizeConstraints() {
  // C on the legs' columns (zero elsewhere): C Cᵀ = L_C L_Cᵀ and Cnᵀ = Cᵀ L_C⁻ᵀ (P = I − Cnᵀ Cn).
  const int sc = static_cast<int>(cand_.size());
  auto Cc = Ccand_.topRows(d_);
  for (int i = 0; i < sc; ++i) Cc.col(i) = C_.col(cand_[i]).head(d_);
  MatrixCC M(d_, d_);
  M.noalias() = Cc * Cc.transpose();
  const Eigen::LLT<MatrixCC> llt_C(M);
  if (!wellConditioned(llt_C, conditionTolerance())) return false;
  auto CnT = CnTcand_.leftCols(d_);
  CnT = Cc.transpose();
  llt_C.matrixU().solveInPlace<Eigen::OnTheRight>(CnT);
  return true;
}

Eigen::MatrixXd ContactSpace::JbarcT() const {
  Eigen::MatrixXd AinvJcT(n_, c_);
  robot_.solveA(AinvJcT, JcT_);
  Eigen::MatrixXd out = AinvJcT.transpose();
  llt_c_.solveInPlace(out);
  return out;
}

void ContactSpace::halfSolveTorque(const Eigen::Ref<const Eigen::VectorXd>& tau) const {
  tmp_n_.head<6>().setZero();
  tmp_n_.tail(k_) = tau;
  robot_.solveAHalf(tmp_n2_, tmp_n_);
}

void ContactSpace::wrench(const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> lambda) const {
  halfSolveTorque(tau);
  tmp_c_.noalias() = X_.topRows(xrows_).transpose() * tmp_n2_.head(xrows_);
  llt_c_.solveInPlace(tmp_c_);
  lambda = lambdaDrift_ - tmp_c_;
}

void ContactSpace::wrenchFunctional(const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::Ref<Eigen::VectorXd> g) const {
  // wᵀ Λ_c J_c A⁻¹ Sᵀ = (A⁻¹ J_cᵀ Λ_c w)ᵀ on the actuated coordinates, A⁻¹ J_cᵀ = Sᵀ X.
  tmp_c_ = w;
  llt_c_.solveInPlace(tmp_c_);
  tmp_n_.tail(n_ - xrows_).setZero();
  tmp_n_.head(xrows_).noalias() = X_.topRows(xrows_) * tmp_c_;
  robot_.solveAHalfTransposed(tmp_n_);
  g = tmp_n_.tail(k_);
}

void ContactSpace::reduce(const Eigen::Ref<const Eigen::MatrixXd>& J, Eigen::Ref<Eigen::MatrixXd> JT) const {
  // J T = J_act + J_base B₀ (on the leg columns) − (J_base Ñ) Ẽᵀ.
  JT = J.rightCols(k_);
  for (size_t a = 0; a < leg_.size(); ++a) JT.col(leg_[a]).noalias() += J.leftCols<6>() * B_.col(a);
  if (f_ == 0) return;
  for (Eigen::Index r0 = 0; r0 < J.rows(); r0 += JNt_.rows()) {
    const Eigen::Index rows = std::min(JNt_.rows(), J.rows() - r0);
    auto JNt = JNt_.topLeftCorner(rows, f_);
    // One column (and one outer product) per free direction: f is 1 to 3, where Eigen's matrix
    // product takes its blocked path for a single column.
    for (int l = 0; l < f_; ++l) {
      JNt.col(l).noalias() = J.middleRows(r0, rows).leftCols<6>() * Nt_.col(l);
      JT.middleRows(r0, rows).noalias() -= JNt.col(l) * Et_.col(l).transpose();
    }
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
  // x ← x − Cnᵀ (Cn x) on the legs' columns, where Cnᵀ can be non-zero.
  if (d_ == 0) return;
  const auto CnT = CnTcand_.leftCols(d_);
  const int sc = static_cast<int>(cand_.size());
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLegColumns, 1> x_cand(sc);
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    for (int i = 0; i < sc; ++i) x_cand[i] = x(cand_[i], j);
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxContactRows, 1> t = CnT.transpose() * x_cand;
    x_cand.noalias() = CnT * t;
    for (int i = 0; i < sc; ++i) x(cand_[i], j) -= x_cand[i];
  }
}

void ContactSpace::liftTransposed(const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::Ref<Eigen::VectorXd> out) const {
  // Tᵀ w = w_act + B₀ᵀ w_base (on the leg columns) − Ẽ (Ñᵀ w_base).
  out = w.tail(k_);
  for (size_t a = 0; a < leg_.size(); ++a) out[leg_[a]] += B_.col(a).dot(w.head<6>());
  if (f_ == 0) return;
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> e = Nt_.transpose() * w.head<6>();
  out.noalias() -= Et_.leftCols(f_) * e;
}

void ContactSpace::accelerationOfTorque(const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> qdd) const {
  // A⁻¹N_cᵀ = A⁻¹ − A⁻¹J_cᵀΛ_cJ_cA⁻¹ = Sᵀ(I − X Λ_c Xᵀ)S with A⁻¹ = SᵀS, S = D^(-1/2) L⁻ᵀ, X = S J_cᵀ.
  halfSolveTorque(tau);
  qdd = tmp_n2_;
  const auto QX = QX_.topRows(xrows_);
  tmp_c_.noalias() = QX.transpose() * qdd.head(xrows_);
  qdd.head(xrows_).noalias() -= QX * tmp_c_;
  robot_.solveAHalfTransposed(qdd);
}

void ContactSpace::taskInverseInertia(const Eigen::Ref<const Eigen::MatrixXd>& J, Eigen::Ref<Eigen::MatrixXd> Y,
                                      Eigen::Ref<Eigen::MatrixXd> W, Eigen::Ref<Eigen::VectorXi> extent,
                                      Eigen::Ref<Eigen::MatrixXd> LstarInv) const {
  // J A⁻¹N_cᵀ Jᵀ = YᵀY − (XᵀY)ᵀ Λ_c (XᵀY) with Y = S Jᵀ, and X Λ_c Xᵀ = Q_X Q_Xᵀ, so the second term
  // is W_cᵀ W_c with W_c = Q_Xᵀ Y = L_c⁻¹ Xᵀ Y (X's rows past xrows_ are zero). The free base
  // directions' term (J_b Ñ)(J_b Ñ)ᵀ joins it as f more rows of W.
  const Eigen::Index m = J.rows();
  // Row j of J is zero past its last non-zero column, and L⁻ᵀ moves entries to ancestors only,
  // which MuJoCo numbers first: Y's column j is zero from extent[j] on (a pelvis row: 6 of n).
  for (Eigen::Index j = 0; j < m; ++j) {
    int e = n_;
    while (e > 0 && J(j, e - 1) == 0.0) --e;
    extent[j] = e;
  }
  Y = J.transpose();
  robot_.solveAHalf(Y, Y);
  W.topRows(c_).noalias() = QX_.topRows(xrows_).transpose() * Y.topRows(xrows_);
  for (int l = 0; l < f_; ++l) W.row(c_ + l).noalias() = (J.leftCols<6>() * Nt_.col(l)).transpose();
  // As dot products, YᵀY over the rows both columns reach (fewer instructions than Eigen's rank
  // updates at these sizes).
  const auto Wr = W.topRows(c_ + f_);
  LstarInv.setZero();
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index i = j; i < m; ++i) {
      const int rows = std::min(extent[i], extent[j]);
      LstarInv(i, j) = Y.col(i).head(rows).dot(Y.col(j).head(rows)) - Wr.col(i).dot(Wr.col(j));
    }
  }
}

void ContactSpace::taskAccelerationOfTorque(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::Ref<const Eigen::MatrixXd>& W,
                                            const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> xdd) const {
  // J Sᵀ(I − Q_XQ_Xᵀ)S v = Yᵀs − (Q_XᵀY)ᵀ(Q_Xᵀs), v = [0; τ] (the free base directions' term of
  // taskInverseInertia() has no part here: [Ñ; 0]ᵀ v = 0).
  halfSolveTorque(tau);
  xdd.noalias() = Y.transpose() * tmp_n2_;
  tmp_c_.noalias() = QX_.topRows(xrows_).transpose() * tmp_n2_.head(xrows_);
  xdd.noalias() -= W.topRows(c_).transpose() * tmp_c_;
}

void ContactSpace::applyPhiPinv(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const {
  // P H P x with H = Tᵀ A T: lifted, through the dense A, and back.
  tmp_k_ = x;
  project(tmp_k_);
  lift(tmp_k_, tmp_n_);
  tmp_n2_.noalias() = robot_.A() * tmp_n_;
  liftTransposed(tmp_n2_, out);
  project(out);
}

}  // namespace armswing::wbc
