#include "robot/robot_view.hpp"

#include <algorithm>
#include <stdexcept>

namespace armswing::robot {

namespace {

// A copy of `m` for a workspace that computes no constraints: no constraint rows, small stack.
mjModel* leanCopy(const mjModel* m) {
  mjModel* c = mj_copyModel(nullptr, m);
  if (!c) throw std::runtime_error("RobotView: mj_copyModel failed");
  c->njmax = 0;
  c->nconmax = 0;
  c->nstack = std::min(m->nstack, RobotView::kStackPerDof2 * m->nv * m->nv);
  return c;
}

}  // namespace

RobotView::RobotView(const mjModel* m)
    : m_(leanCopy(m)),
      d_(mj_makeData(m_)),
      A_(m->nv, m->nv),
      bias_(m->nv),
      qvel_(m->nv),
      jacp_(3, m->nv),
      jacr_(3, m->nv),
      com_jac_(3, m->nv) {
  if (!d_) {
    mj_deleteModel(m_);
    throw std::runtime_error("RobotView: mj_makeData failed");
  }
  A_.setZero();  // finishUpdate writes only qM's sparsity pattern
  for (int b = 0; b < m->nbody; ++b) total_mass_ += m->body_mass[b];
  for (int b = 0; b < m->nbody; ++b) subtree_share_.push_back(m->body_subtreemass[b] / m->body_subtreemass[0]);
  // qLD's row i holds L(i, i) at dof_Madr[i], then L(i, j) for its ancestors j, nearest first.
  anc_first_.push_back(0);
  for (int i = 0; i < m_->nv; ++i) {
    int adr = m_->dof_Madr[i] + 1;
    for (int j = m_->dof_parentid[i]; j >= 0 && !m_->dof_simplenum[i]; j = m_->dof_parentid[j]) {
      anc_dof_.push_back(j);
      anc_adr_.push_back(adr++);
    }
    anc_first_.push_back(static_cast<int>(anc_dof_.size()));
  }
  update(m->qpos0, d_->qvel);
}

RobotView::~RobotView() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void RobotView::update(const mjtNum* qpos, const mjtNum* qvel) {
  mju_copy(d_->qpos, qpos, m_->nq);
  mju_copy(d_->qvel, qvel, m_->nv);
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  mj_crb(m_, d_);
  mj_factorM(m_, d_);
  mj_comVel(m_, d_);
  mj_rne(m_, d_, 0, d_->qfrc_bias);
  finishUpdate();
}

void RobotView::updateFromStep(const mjData* d) {
  const mjModel* m = m_;
  // mj_fwdPosition: mj_kinematics, mj_comPos, mj_crb, mj_factorM.
  mju_copy(d_->qpos, d->qpos, m->nq);
  mju_copy(d_->xpos, d->xpos, 3 * m->nbody);
  mju_copy(d_->xquat, d->xquat, 4 * m->nbody);
  mju_copy(d_->xmat, d->xmat, 9 * m->nbody);
  mju_copy(d_->xipos, d->xipos, 3 * m->nbody);
  mju_copy(d_->ximat, d->ximat, 9 * m->nbody);
  mju_copy(d_->xanchor, d->xanchor, 3 * m->njnt);
  mju_copy(d_->xaxis, d->xaxis, 3 * m->njnt);
  mju_copy(d_->geom_xpos, d->geom_xpos, 3 * m->ngeom);
  mju_copy(d_->geom_xmat, d->geom_xmat, 9 * m->ngeom);
  mju_copy(d_->site_xpos, d->site_xpos, 3 * m->nsite);
  mju_copy(d_->site_xmat, d->site_xmat, 9 * m->nsite);
  mju_copy(d_->subtree_com, d->subtree_com, 3 * m->nbody);
  mju_copy(d_->cinert, d->cinert, 10 * m->nbody);
  mju_copy(d_->cdof, d->cdof, 6 * m->nv);
  mju_copy(d_->crb, d->crb, 10 * m->nbody);
  mju_copy(d_->qM, d->qM, m->nM);
  mju_copy(d_->qLD, d->qLD, m->nM);
  mju_copy(d_->qLDiagInv, d->qLDiagInv, m->nv);
  mju_copy(d_->qLDiagSqrtInv, d->qLDiagSqrtInv, m->nv);
  // mj_fwdVelocity: mj_comVel, mj_rne (qfrc_bias).
  mju_copy(d_->qvel, d->qvel, m->nv);
  mju_copy(d_->cvel, d->cvel, 6 * m->nbody);
  mju_copy(d_->cdof_dot, d->cdof_dot, 6 * m->nv);
  mju_copy(d_->qfrc_bias, d->qfrc_bias, m->nv);
  finishUpdate();
}

void RobotView::finishUpdate() {
  // Body accelerations at q̈ = 0 (cacc), for the J̇q̇ queries: mj_rnePostConstraint's forward pass
  // in its arithmetic, without the body forces it also forms (only the COM's bias would use them).
  // cacc_b = cacc_parent + Σ_j cdof_dot_j q̇_j over body b's dofs; the world accelerates at −g.
  mjtNum* cacc = d_->cacc;
  mju_zero(cacc, 3);
  mju_scl3(cacc + 3, m_->opt.gravity, -1.0);
  for (int b = 1; b < m_->nbody; ++b) {
    const int adr = m_->body_dofadr[b], num = m_->body_dofnum[b];
    mjtNum tmp[6] = {0, 0, 0, 0, 0, 0};
    if (num > 0) mju_mulMatTVec(tmp, d_->cdof_dot + 6 * adr, d_->qvel + adr, num, 6);
    mju_add(cacc + 6 * b, cacc + 6 * m_->body_parentid[b], tmp, 6);
  }
  // mj_fullM without its clearing of all n² entries: A's entries outside qM's sparsity (dof
  // pairs that are not ancestor and descendant) stay at the zero set in the constructor.
  // Symmetric, so row/column-major does not matter.
  double* A = A_.data();
  const int nv = m_->nv;
  for (int i = 0, adr = 0; i < nv; ++i) {
    for (int j = i; j >= 0; j = m_->dof_parentid[j], ++adr) {
      A[i * nv + j] = d_->qM[adr];
      A[j * nv + i] = d_->qM[adr];
    }
  }
  bias_ = Eigen::Map<const Eigen::VectorXd>(d_->qfrc_bias, m_->nv);
  qvel_ = Eigen::Map<const Eigen::VectorXd>(d_->qvel, m_->nv);
  jac_site_ = -1;
  com_jac_valid_ = false;
  com_bias_valid_ = false;
  bias_objtype_ = bias_objid_ = -1;
}

namespace {

// Applies a solve with MuJoCo's factor of A (mj_solveM: A⁻¹ Y; mj_solveM2: D^(-1/2) L⁻ᵀ Y)
// to every column of Y; column-major columns are contiguous n-vectors, the layout MuJoCo expects.
void solveColumns(void (*solve)(const mjModel*, mjData*, mjtNum*, const mjtNum*, int), const mjModel* m, mjData* d,
                  Eigen::Ref<Eigen::MatrixXd> X, const Eigen::Ref<const Eigen::MatrixXd>& Y) {
  const int cols = static_cast<int>(Y.cols());
  if (X.outerStride() == m->nv && Y.outerStride() == m->nv) {
    solve(m, d, X.data(), Y.data(), cols);
    return;
  }
  for (int j = 0; j < cols; ++j) solve(m, d, X.col(j).data(), Y.col(j).data(), 1);
}

}  // namespace

void RobotView::solveA(Eigen::Ref<Eigen::MatrixXd> X, const Eigen::Ref<const Eigen::MatrixXd>& Y) const {
  solveColumns(mj_solveM, m_, d_, X, Y);
}

void RobotView::solveAHalf(Eigen::Ref<Eigen::MatrixXd> X, const Eigen::Ref<const Eigen::MatrixXd>& Y) const {
  const int nv = m_->nv;
  const mjtNum* qLD = d_->qLD;
  const mjtNum* sqrt_inv = d_->qLDiagSqrtInv;
  for (Eigen::Index c = 0; c < Y.cols(); ++c) {
    mjtNum* x = X.col(c).data();
    const mjtNum* y = Y.col(c).data();
    // Past y's last non-zero entry nothing moves (ancestors come first): x = y D^(-1/2) there.
    int end = nv;
    for (; end > 0 && y[end - 1] == 0.0; --end) x[end - 1] = y[end - 1] * sqrt_inv[end - 1];
    for (int i = 0; i < end; ++i) x[i] = y[i];
    // x ← L⁻ᵀ x: from the leaves to the root, each entry leaves its ancestors (dof 0 has none).
    for (int i = end - 1; i > 0; --i) {
      const mjtNum xi = x[i];
      if (xi == 0.0) continue;
      for (int r = anc_first_[i]; r < anc_first_[i + 1]; ++r) x[anc_dof_[r]] -= qLD[anc_adr_[r]] * xi;
    }
    for (int i = 0; i < end; ++i) x[i] *= sqrt_inv[i];
  }
}

void RobotView::solveAHalfTransposed(Eigen::Ref<Eigen::VectorXd> x) const {
  const int nv = m_->nv;
  const mjtNum* qLD = d_->qLD;
  const mjtNum* sqrt_inv = d_->qLDiagSqrtInv;
  for (int i = 0; i < nv; ++i) x[i] *= sqrt_inv[i];
  // x ← L⁻¹ x: from the root to the leaves, each entry takes its ancestors' (final) values.
  for (int i = 1; i < nv; ++i) {
    mjtNum sum = 0.0;
    for (int r = anc_first_[i]; r < anc_first_[i + 1]; ++r) sum += qLD[anc_adr_[r]] * x[anc_dof_[r]];
    x[i] -= sum;
  }
}

void RobotView::siteJacobian(int site_id, Eigen::Ref<Eigen::MatrixXd> J_W_site) const {
  if (site_id != jac_site_) mj_jacSite(m_, d_, jacp_.data(), jacr_.data(), site_id);
  jac_site_ = site_id;
  J_W_site.topRows<3>() = jacp_;
  J_W_site.bottomRows<3>() = jacr_;
}

void RobotView::bodyAngularJacobian(int body_id, Eigen::Ref<Eigen::MatrixXd> J_W_body) const {
  mj_jacBody(m_, d_, nullptr, jacr_.data(), body_id);
  jac_site_ = -1;
  J_W_body = jacr_;
}

void RobotView::bodyLinearJacobian(int body_id, Eigen::Ref<Eigen::MatrixXd> J_W_body) const {
  mj_jacBody(m_, d_, jacp_.data(), nullptr, body_id);
  jac_site_ = -1;
  J_W_body = jacp_;
}

void RobotView::comJacobian(Eigen::Ref<Eigen::MatrixXd> J_W_com) const {
  // Dof j moves the subtree of its body b rigidly with the spatial velocity cdof_j = [ω; v] about
  // subtree_com[root(b)], so it moves the whole-body COM by m_b,sub (v + ω × (c_b,sub − c_root))/M.
  if (com_jac_valid_) {
    J_W_com = com_jac_;
    return;
  }
  const mjtNum* com = d_->subtree_com;
  for (int j = 0; j < m_->nv; ++j) {
    const int b = m_->dof_bodyid[j];
    const mjtNum* w = d_->cdof + 6 * j;
    const mjtNum* v = w + 3;
    const mjtNum* c = com + 3 * b;
    const mjtNum* o = com + 3 * m_->body_rootid[b];
    const double r0 = c[0] - o[0], r1 = c[1] - o[1], r2 = c[2] - o[2];
    const double share = subtree_share_[b];
    double* col = com_jac_.data() + 3 * j;
    col[0] = share * (v[0] + (w[1] * r2 - w[2] * r1));
    col[1] = share * (v[1] + (w[2] * r0 - w[0] * r2));
    col[2] = share * (v[2] + (w[0] * r1 - w[1] * r0));
  }
  com_jac_valid_ = true;
  J_W_com = com_jac_;
}

Eigen::Matrix<double, 6, 1> RobotView::objectBiasAcceleration(int objtype, int objid) const {
  if (objtype == bias_objtype_ && objid == bias_objid_) return bias_acc_;
  mjtNum acc_rot_lin[6];
  mj_objectAcceleration(m_, d_, objtype, objid, acc_rot_lin, 0);
  Eigen::Matrix<double, 6, 1> out;
  // MuJoCo's world body accelerates at -gravity in cacc; remove it to get J̇q̇ alone.
  for (int i = 0; i < 3; ++i) out[i] = acc_rot_lin[3 + i] + m_->opt.gravity[i];
  for (int i = 0; i < 3; ++i) out[3 + i] = acc_rot_lin[i];
  bias_objtype_ = objtype, bias_objid_ = objid, bias_acc_ = out;
  return out;
}

Eigen::Matrix<double, 6, 1> RobotView::siteBiasAcceleration(int site_id) const {
  return objectBiasAcceleration(mjOBJ_SITE, site_id);
}

Eigen::Matrix<double, 6, 1> RobotView::bodyBiasAcceleration(int body_id) const {
  return objectBiasAcceleration(mjOBJ_XBODY, body_id);
}

Eigen::Vector3d RobotView::comBiasAcceleration() const {
  // Σ_b m_b a_b / M, a_b the classical acceleration of body b's COM c_b at q̈ = 0: from its
  // spatial velocity [ω; v] and acceleration [α; a] about subtree_com of its tree's root o (cvel,
  // cacc), a_b = a + α × r + ω × (v + ω × r), r = c_b − o. cacc holds the world's −g, removed here.
  // Formed once per update (com_x and com_y each ask).
  if (com_bias_valid_) return com_bias_;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int b = 1; b < m_->nbody; ++b) {
    const Eigen::Map<const Eigen::Vector3d> w(d_->cvel + 6 * b), v(d_->cvel + 6 * b + 3);
    const Eigen::Map<const Eigen::Vector3d> alpha(d_->cacc + 6 * b), a(d_->cacc + 6 * b + 3);
    const Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(d_->xipos + 3 * b) -
                              Eigen::Map<const Eigen::Vector3d>(d_->subtree_com + 3 * m_->body_rootid[b]);
    sum += m_->body_mass[b] * (a + alpha.cross(r) + w.cross(v + w.cross(r)));
  }
  com_bias_ = sum / total_mass_ + Eigen::Map<const Eigen::Vector3d>(m_->opt.gravity);
  com_bias_valid_ = true;
  return com_bias_;
}

Eigen::Vector3d RobotView::p_W_site(int site_id) const {
  return Eigen::Map<const Eigen::Vector3d>(d_->site_xpos + 3 * site_id);
}

Eigen::Matrix3d RobotView::R_W_site(int site_id) const {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->site_xmat + 9 * site_id);
}

Eigen::Vector3d RobotView::p_W_body(int body_id) const {
  return Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * body_id);
}

Eigen::Matrix3d RobotView::R_W_body(int body_id) const {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * body_id);
}

Eigen::Vector3d RobotView::p_W_com() const { return Eigen::Map<const Eigen::Vector3d>(d_->subtree_com); }

}  // namespace armswing::robot
