#include "wbc/controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace armswing::wbc {

// Task-space buffers for one support mode; every size is fixed by (n, k, c, m).
struct ModeWorkspace {
  ModeWorkspace(const robot::RobotView& robot, Support s, const FrameIds& ids)
      : support(s),
        cs(robot, s == Support::Double ? std::vector<int>{ids.sole_site[0], ids.sole_site[1]}
                                       : std::vector<int>{ids.sole_site[s == Support::Left ? 0 : 1]}),
        m(WholeBodyController::taskRows(s)),
        J(m, robot.nv()),
        Jdqd(m),
        xdd_ref(m),
        JT(m, robot.nu()),
        RJstarT(robot.nu(), m),
        LstarInv(m, m),
        ldlt_task(m),
        F(m),
        tmp_m(m),
        tau_task(robot.nu()),
        tau_null(robot.nu()),
        tau_post(robot.nu()),
        qdd_post(robot.nu()),
        tau_proj(robot.nu()),
        Gbar(robot.nu()),
        G(robot.nu()),
        g(robot.nu()),
        tmp_k(robot.nu()),
        lambda(cs.rows()),
        Jsite(6, robot.nv()),
        x_err(m) {}

  Support support;
  ContactSpace cs;
  int m;
  Eigen::MatrixXd J;
  Eigen::VectorXd Jdqd, xdd_ref;
  // J T (m×k; J* = J T P), R (J T)ᵀ (k×m, Φ = RᵀR), Λ*⁻¹ (m×m, lower triangle).
  Eigen::MatrixXd JT, RJstarT, LstarInv;
  // Λ*⁻¹ factored with diagonal pivoting, so its pivot ratio reveals a task losing rank (plain
  // Cholesky missed the straight-kneed single support by six orders of magnitude).
  Eigen::LDLT<Eigen::MatrixXd> ldlt_task;
  Eigen::VectorXd F, tmp_m;
  Eigen::VectorXd tau_task, tau_null, tau_post, qdd_post;
  Eigen::VectorXd tau_proj;  // N*ᵀ τ_null (k)
  Eigen::VectorXd Gbar, G;  // Ḡ (k) and G (k, a row stored as a column)
  Eigen::VectorXd g;        // stance-foot m_z row of J̄_cᵀSᵀ (k)
  Eigen::VectorXd tmp_k;    // scratch k
  Eigen::VectorXd lambda;
  Eigen::Matrix<double, 12, 6> Z;  // internal-force basis (double support)
  Eigen::MatrixXd Jsite;    // scratch 6×n
  Eigen::VectorXd x_err;    // task position errors (m or rad per row)

  // out = N*ᵀ x = x − J*ᵀ Λ* (J* Φ x) (k), with J* Φ x = (R (J T)ᵀ)ᵀ (R x); x, out, tmp_k distinct.
  void applyNstarT(const Eigen::VectorXd& x, Eigen::VectorXd& out) {
    tmp_k = x;
    cs.applyPhiRoot(tmp_k);
    tmp_m.noalias() = RJstarT.transpose() * tmp_k;
    ldlt_task.solveInPlace(tmp_m);
    out.noalias() = JT.transpose() * tmp_m;
    cs.project(out);
    out = x - out;
  }
  // out = N* x = x − Φ J*ᵀ Λ* (J* x) (k), with Φ J*ᵀ = Rᵀ (R (J T)ᵀ); x, out, tmp_k distinct.
  void applyNstar(const Eigen::VectorXd& x, Eigen::VectorXd& out) {
    out = x;
    cs.project(out);
    tmp_m.noalias() = JT * out;
    ldlt_task.solveInPlace(tmp_m);
    tmp_k.noalias() = RJstarT * tmp_m;
    cs.applyPhiRootT(tmp_k);
    out = x - tmp_k;
  }
};

namespace {

// Rotation vector (axis·angle, W) that takes R to R_d: log(R_d Rᵀ).
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_d, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(R_d * R.transpose()));
  return aa.angle() * aa.axis();
}

// Skew-symmetric cross-product matrix [v]×.
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace

WholeBodyController::WholeBodyController(const robot::RobotView& robot, const FrameIds& ids,
                                         const Eigen::VectorXd& q_nominal, const Eigen::VectorXd& torque_limit,
                                         const Eigen::VectorXd& range_margin, const Gains& gains)
    : robot_(robot),
      ids_(ids),
      q_nominal_(q_nominal),
      torque_limit_(torque_limit),
      range_margin_(range_margin),
      gains_(gains),
      n_(robot.nv()),
      k_(robot.nu()) {
  for (Support s : {Support::Double, Support::Left, Support::Right}) {
    modes_[static_cast<int>(s)] = std::make_unique<ModeWorkspace>(robot, s, ids);
  }
  result_.tau = Eigen::VectorXd::Zero(k_);
  result_.in_range_margin = Eigen::VectorXi::Zero(k_);
  for (auto& w : result_.wrench_pred) w.setZero();
  // Joint ranges of the actuated hinges (actuator i drives joint i + 1); unlimited: ±∞.
  const mjModel* m = robot.model();
  q_lo_ = Eigen::VectorXd::Constant(k_, -std::numeric_limits<double>::infinity());
  q_hi_ = Eigen::VectorXd::Constant(k_, std::numeric_limits<double>::infinity());
  for (int i = 0; i < k_; ++i) {
    const int joint = m->actuator_trnid[2 * i];
    if (m->jnt_limited[joint]) q_lo_[i] = m->jnt_range[2 * joint], q_hi_[i] = m->jnt_range[2 * joint + 1];
  }
  // A nominal posture inside a range margin would have the range-keeping spring fight the posture
  // level from the first tick on. Both come from armswing's own model and code, not from the
  // user, so this is an internal invariant (std::logic_error, exit 3), not bad input.
  for (int i = 0; i < k_; ++i) {
    const double margin = range_margin_[i];
    if (!(margin > 0.0)) continue;
    if (q_nominal_[i] < q_lo_[i] + margin || q_nominal_[i] > q_hi_[i] - margin) {
      std::ostringstream msg;
      msg << "WholeBodyController: joint " << i << " (" << mj_id2name(m, mjOBJ_JOINT, m->actuator_trnid[2 * i])
          << "): nominal angle " << q_nominal_[i] << " rad lies inside its range margin " << margin
          << " rad of the range [" << q_lo_[i] << ", " << q_hi_[i] << "] rad; allowed: ["
          << q_lo_[i] + margin << ", " << q_hi_[i] - margin << "] rad";
      throw std::logic_error(msg.str());
    }
  }
}

WholeBodyController::~WholeBodyController() = default;

const ContactSpace& WholeBodyController::contactSpace(Support s) const { return modes_[static_cast<int>(s)]->cs; }
const Eigen::MatrixXd& WholeBodyController::taskJacobian(Support s) const { return modes_[static_cast<int>(s)]->J; }
const Eigen::VectorXd& WholeBodyController::taskBiasAcceleration(Support s) const {
  return modes_[static_cast<int>(s)]->Jdqd;
}
const Eigen::VectorXd& WholeBodyController::taskAccelerationRef(Support s) const {
  return modes_[static_cast<int>(s)]->xdd_ref;
}
Eigen::MatrixXd WholeBodyController::taskNullSpaceT(Support s) const {
  // Column by column through the tick's own N*ᵀ application, so tests check what the tick uses.
  ModeWorkspace& w = *modes_[static_cast<int>(s)];
  Eigen::MatrixXd NstarT(k_, k_);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(k_), column(k_);
  for (int j = 0; j < k_; ++j) {
    e[j] = 1.0;
    w.applyNstarT(e, column);
    NstarT.col(j) = column;
    e[j] = 0.0;
  }
  return NstarT;
}

void WholeBodyController::predictAcceleration(Support s, const Eigen::VectorXd& tau, Eigen::VectorXd& qdd) const {
  // q̈ = q̈₀ + A⁻¹N_cᵀSᵀτ = q̈₀ + T Φ τ.
  ModeWorkspace& w = *modes_[static_cast<int>(s)];
  w.tmp_k = tau;
  w.cs.applyPhiRoot(w.tmp_k);
  w.cs.applyPhiRootT(w.tmp_k);
  qdd.resize(n_);
  w.cs.lift(w.tmp_k, qdd);
  qdd += w.cs.qddDrift();
}

void WholeBodyController::buildTasks(ModeWorkspace& w, const TaskReference& ref) {
  const double kp = gains_.task_kp, kd = gains_.task_kd;
  const Eigen::VectorXd& qd = robot_.qvel();
  int r = 0;

  // Horizontal COM (2 rows).
  robot_.comJacobian(w.Jsite.topRows(3));
  w.J.middleRows(r, 2) = w.Jsite.topRows(2);
  {
    const Eigen::Vector2d p = robot_.p_W_com().head<2>();
    const Eigen::Vector2d v = w.Jsite.topRows(2) * qd;
    w.Jdqd.segment<2>(r) = robot_.comBiasAcceleration().head<2>();
    w.x_err.segment<2>(r) = ref.p_W_com - p;
    w.xdd_ref.segment<2>(r) = ref.a_W_com + kd * (ref.v_W_com - v) + kp * (ref.p_W_com - p);
    result_.err_com = (ref.p_W_com - p).norm();
  }
  r += 2;

  // Pelvis height (1 row).
  robot_.bodyLinearJacobian(ids_.pelvis, w.Jsite.topRows(3));
  w.J.row(r) = w.Jsite.row(2);
  {
    const double z = robot_.p_W_body(ids_.pelvis).z();
    const double vz = w.Jsite.row(2).dot(qd);
    w.Jdqd[r] = robot_.bodyBiasAcceleration(ids_.pelvis)[2];
    w.x_err[r] = ref.z_W_pelvis - z;
    w.xdd_ref[r] = ref.az_W_pelvis + kd * (ref.vz_W_pelvis - vz) + kp * (ref.z_W_pelvis - z);
    result_.err_pelvis_z = std::abs(ref.z_W_pelvis - z);
  }
  r += 1;

  // Pelvis, torso and head orientation (3 rows each); desired ω and ω̇ are zero.
  const std::array<int, 3> bodies{ids_.pelvis, ids_.torso, ids_.head};
  const std::array<const Eigen::Matrix3d*, 3> targets{&ref.R_W_pelvis, &ref.R_W_torso, &ref.R_W_head};
  const std::array<double*, 3> errs{&result_.err_pelvis_ori, &result_.err_chest_ori, &result_.err_head_ori};
  for (int i = 0; i < 3; ++i) {
    robot_.bodyAngularJacobian(bodies[i], w.J.middleRows(r, 3));
    const Eigen::Vector3d e = orientationError(*targets[i], robot_.R_W_body(bodies[i]));
    const Eigen::Vector3d omega = w.J.middleRows(r, 3) * qd;
    w.Jdqd.segment<3>(r) = robot_.bodyBiasAcceleration(bodies[i]).tail<3>();
    w.x_err.segment<3>(r) = e;
    w.xdd_ref.segment<3>(r) = kp * e - kd * omega;
    *errs[i] = e.norm();
    r += 3;
  }

  // Swing sole position and orientation (6 rows, single support only).
  if (w.support != Support::Double) {
    const int site = ids_.sole_site[w.support == Support::Left ? 1 : 0];
    robot_.siteJacobian(site, w.J.middleRows(r, 6));
    const Eigen::Matrix<double, 6, 1> v = w.J.middleRows(r, 6) * qd;
    w.Jdqd.segment<6>(r) = robot_.siteBiasAcceleration(site);
    const Eigen::Vector3d ep = ref.p_W_swing - robot_.p_W_site(site);
    const Eigen::Vector3d eo = orientationError(ref.R_W_swing, robot_.R_W_site(site));
    w.x_err.segment<3>(r) = ep;
    w.x_err.segment<3>(r + 3) = eo;
    w.xdd_ref.segment<3>(r) = ref.a_W_swing + kd * (ref.v_W_swing - v.head<3>()) + kp * ep;
    w.xdd_ref.segment<3>(r + 3) = kp * eo - kd * v.tail<3>();
    result_.err_swing_pos = ep.norm();
    result_.err_swing_ori = eo.norm();
  } else {
    result_.err_swing_pos = 0.0;
    result_.err_swing_ori = 0.0;
  }
}

ControlStatus WholeBodyController::distributeLoad(ModeWorkspace& w, const TaskReference& ref) {
  // Internal wrenches: y = (f, m) on the left sole, its opposite (transported) on the right.
  // They leave every acceleration unchanged; λ changes by −Z y (controller-math.md §1).
  const ContactSpace& cs = w.cs;
  const Eigen::Vector3d d_LR = robot_.p_W_site(ids_.sole_site[0]) - robot_.p_W_site(ids_.sole_site[1]);
  w.Z.setZero();
  w.Z.topRows<6>().setIdentity();
  w.Z.block<3, 3>(6, 0) = -Eigen::Matrix3d::Identity();
  w.Z.block<3, 3>(9, 0) = -skew(d_LR);
  w.Z.block<3, 3>(9, 3) = -Eigen::Matrix3d::Identity();

  cs.wrench(result_.tau, w.lambda);
  const Eigen::Vector3d f_net = w.lambda.segment<3>(0) + w.lambda.segment<3>(6);
  const double share = std::clamp(ref.load_share_left, 0.0, 1.0);
  Eigen::Matrix<double, 12, 1> residual = w.lambda;  // λ − λ_des
  residual.segment<3>(0) -= share * f_net;
  residual.segment<3>(6) -= (1.0 - share) * f_net;
  // Weights: forces 1/N²; moments 1/(N·m)² scaled by 1/(share + 0.05)² per foot, so a lightly
  // loaded foot (just landed, about to lift) is asked for almost no moment: its CoP stays inside.
  const auto momentWeight = [](double s) { return 1.0 / ((s + 0.05) * (s + 0.05)); };
  const double wL = momentWeight(share), wR = momentWeight(1.0 - share);
  Eigen::Matrix<double, 12, 1> weight;
  weight << 1, 1, 1, wL, wL, wL, 1, 1, 1, wR, wR, wR;
  const Eigen::Matrix<double, 12, 6> WZ = weight.asDiagonal() * w.Z;
  const Eigen::Matrix<double, 6, 6> H = w.Z.transpose() * WZ;
  // H = diag(w_L) + Z_Rᵀ diag(w_R) Z_R ⪰ diag(w_L) ≥ 0.9 I for finite inputs, so it fails only on a
  // non-finite load share or sole position, or on soles absurdly far apart (pivot ratio ~ 1/|d_LR|²).
  if (!H.allFinite() || !residual.allFinite()) return ControlStatus::NonFinite;
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt_H(H);  // fixed size: no allocation
  if (!wellConditioned(llt_H, ContactSpace::conditionTolerance())) return ControlStatus::SingularContact;
  const Eigen::Matrix<double, 6, 1> y = llt_H.solve(WZ.transpose() * residual);
  // τ_int = (J_cᵀ Z y) on the actuated joints.
  const Eigen::Matrix<double, 12, 1> Zy = w.Z * y;
  result_.tau.noalias() += cs.Jc().rightCols(k_).transpose() * Zy;
  return ControlStatus::Ok;
}

const ControlResult& WholeBodyController::compute(const TaskReference& ref) {
  ModeWorkspace& w = *modes_[static_cast<int>(ref.support)];
  ContactSpace& cs = w.cs;
  result_.status = ControlStatus::Ok;
  result_.moment_level_dropped = false;
  result_.task_pivot_ratio = 0.0;
  if (!cs.compute()) {
    result_.status = ControlStatus::SingularContact;
    return result_;
  }
  buildTasks(w, ref);

  // Tasks (eqs. 5-10): J* = J Ū = J T P, Λ*⁻¹ = J* Φ J*ᵀ = (R J*ᵀ)ᵀ(R J*ᵀ) (Φ P = Φ, so R (J T)ᵀ
  // serves), c_x = J̇q̇ + J q̈₀, F = Λ*(ẍ_ref − c_x), τ = J*ᵀF.
  cs.reduce(w.J, w.JT);
  w.RJstarT = w.JT.transpose();
  cs.applyPhiRoot(w.RJstarT);
  w.LstarInv.setZero();
  w.LstarInv.selfadjointView<Eigen::Lower>().rankUpdate(w.RJstarT.transpose());
  w.ldlt_task.compute(w.LstarInv);
  result_.task_pivot_ratio = choleskyPivotRatio(w.ldlt_task);
  if (!(result_.task_pivot_ratio >= taskPivotTolerance())) {
    result_.status = ControlStatus::SingularTask;
    return result_;
  }
  w.F = w.xdd_ref - w.Jdqd;
  w.F.noalias() -= w.J * cs.qddDrift();
  w.ldlt_task.solveInPlace(w.F);
  w.tau_task.noalias() = w.JT.transpose() * w.F;
  cs.project(w.tau_task);

  // Posture (controller-math.md §4): τ_post = Φ⁺(q̈_post − c_s) on the actuated joints.
  {
    const mjtNum* qpos = robot_.data()->qpos;
    const Eigen::Map<const Eigen::VectorXd> q_act(qpos + robot::kBaseQposDim, k_);
    const auto qd_act = robot_.qvel().tail(k_);
    w.qdd_post = gains_.posture_kp * (q_nominal_ - q_act) - gains_.posture_kd * qd_act;
    // Range keeping: inside range_margin of a joint's range limit, a stiff spring and damper push
    // it back, so null-space motion (the arms) does not rest on a limit the controller does not model.
    for (int i = 0; i < k_; ++i) {
      result_.in_range_margin[i] = 0;
      if (range_margin_[i] <= 0.0) continue;
      const double into_lo = (q_lo_[i] + range_margin_[i]) - q_act[i];
      const double into_hi = q_act[i] - (q_hi_[i] - range_margin_[i]);
      if (into_lo > 0) w.qdd_post[i] += kLimitStiffness * into_lo - (qd_act[i] < 0 ? kLimitDamping * qd_act[i] : 0.0);
      if (into_hi > 0) w.qdd_post[i] -= kLimitStiffness * into_hi + (qd_act[i] > 0 ? kLimitDamping * qd_act[i] : 0.0);
      result_.in_range_margin[i] = into_lo > 0 || into_hi > 0 ? 1 : 0;
    }
    w.qdd_post -= cs.qddDrift().tail(k_);
    cs.applyPhiPinv(w.qdd_post, w.tau_post);
  }

  // Stance-foot vertical moment (eqs. 13-17), single support only.
  result_.m_z_task = 0.0;
  if (ref.support != Support::Double && moment_policy_.limited) {
    const int row = kWrenchRowMomentZ;  // of the single stance foot
    cs.wrenchRow(row, w.g);
    w.applyNstar(w.g, w.G);  // G = g N*ᵀ, stored as a column
    // Ḡ = Φ⁻¹Gᵀ/(GΦ⁻¹Gᵀ): the dynamically consistent inverse of a torque→force map (the same
    // relation as J*ᵀ to J̄*ᵀ = Λ*J*Φ), i.e. the torque of least acceleration energy giving m̃.
    cs.applyPhiPinv(w.G, w.tau_null);  // Φ⁻¹ Gᵀ
    const double GPhiG = w.G.dot(w.tau_null);
    cs.applyPhiPinv(w.g, w.tmp_k);  // Φ⁻¹ gᵀ
    const double gPhig = w.g.dot(w.tmp_k);
    const double m_z_task = cs.lambdaDrift()[row] - w.g.dot(w.tau_task);
    const double m_z_free = m_z_task - w.G.dot(w.tau_post);
    const double m_d = std::clamp(m_z_free, -moment_policy_.limit_Nm, moment_policy_.limit_Nm);
    result_.m_z_task = m_z_task;
    // Relative test (an absolute one depends on the body's mass and size): N* is a Φ⁻¹-orthogonal
    // projector (Φ⁻¹N* = Φ⁻¹ − J*ᵀΛ*J* is symmetric), so GΦ⁻¹Gᵀ / gΦ⁻¹gᵀ ∈ [0, 1] is the share of
    // the moment's torque authority the tasks leave. |Ḡ| grows as 1/√(GΦ⁻¹Gᵀ): below the tolerance
    // G is rounding noise and m̃ would need 1/√tol = 10⁶ times the torque it needs with no tasks.
    if (GPhiG > kMomentAuthorityTolerance * gPhig) {
      w.Gbar = w.tau_null / GPhiG;
      // τ_null = Ḡ m̃ + (I − Ḡ G) τ_post
      const double m_tilde = m_z_task - m_d;
      w.tau_null = w.tau_post - w.Gbar * w.G.dot(w.tau_post) + w.Gbar * m_tilde;
    } else {
      w.tau_null = w.tau_post;
      result_.moment_level_dropped = true;
    }
  } else {
    w.tau_null = w.tau_post;
  }
  // Task null space N*ᵀ = I − J*ᵀ J̄*ᵀ with J̄*ᵀ = Λ* J* Φ (eq. 12), applied without forming it.
  w.applyNstarT(w.tau_null, w.tau_proj);
  result_.tau = w.tau_task + w.tau_proj;

  if (ref.support == Support::Double) {
    result_.status = distributeLoad(w, ref);
    if (result_.status != ControlStatus::Ok) return result_;
  }

  // Before the limits: clipping would turn ±∞ into ±limit and hide it (NaN would pass through).
  if (!result_.tau.allFinite()) {
    result_.status = ControlStatus::NonFinite;
    return result_;
  }
  // Torque limits.
  result_.saturated = 0;
  for (int i = 0; i < k_; ++i) {
    const double lim = torque_limit_[i];
    if (std::abs(result_.tau[i]) > lim) {
      result_.tau[i] = std::clamp(result_.tau[i], -lim, lim);
      ++result_.saturated;
    }
  }

  // Predicted contact wrench for the torque actually applied (eq. 3).
  cs.wrench(result_.tau, w.lambda);
  for (auto& wr : result_.wrench_pred) wr.setZero();
  if (ref.support == Support::Double) {
    result_.wrench_pred[0] = w.lambda.segment<6>(0);
    result_.wrench_pred[1] = w.lambda.segment<6>(6);
    result_.m_z_pred = 0.0;
  } else {
    const int foot = ref.support == Support::Left ? 0 : 1;
    result_.wrench_pred[foot] = w.lambda.segment<6>(0);
    result_.m_z_pred = w.lambda[kWrenchRowMomentZ];
    if (!moment_policy_.limited) result_.m_z_task = result_.m_z_pred;
  }
  return result_;
}

}  // namespace armswing::wbc
