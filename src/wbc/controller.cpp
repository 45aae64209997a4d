#include "wbc/controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace armswing::wbc {

// Task-space buffers for one contact set; every size is fixed by (n, k, c, m).
struct ModeWorkspace {
  ModeWorkspace(const robot::RobotView& robot, const ContactSet& set, const std::vector<TaskSpec>& tasks)
      : contacts(set),
        cs(robot, contactsInRowOrder(set, foot_of_contact)),
        m(0),
        tau_task(robot.nu()),
        tau_post(robot.nu()),
        qdd_post(robot.nu()),
        tau_proj(robot.nu()),
        Gbar(robot.nu()),
        g(robot.nu()),
        tmp_k(robot.nu()),
        lambda(cs.rows()),
        mz_weights(cs.rows()),
        fz_weights(cs.rows()),
        g_fz(robot.nu()),
        Jsite(6, robot.nv()) {
    fz_weights.setZero();
    fz_weights[kWrenchRowForceZ] = 1.0;  // the first contact's f_z (the stance's in single support)
    for (int i = 0; i < static_cast<int>(tasks.size()); ++i) {
      if (!taskActive(tasks[i], set)) continue;
      active.push_back(i);
      task_row.push_back(m);
      m += taskRows(tasks[i]);
    }
    J.resize(m, robot.nv());
    Jdqd.resize(m);
    xdd_ref.resize(m);
    JT.resize(m, robot.nu());
    Y.resize(robot.nv(), m);
    W.resize(cs.rows() + 6, m);
    extent.resize(m);
    LstarInv.resize(m, m);
    ldlt_task = Eigen::LDLT<Eigen::MatrixXd>(m);
    F.resize(m);
    tmp_m.resize(m);
    stance_foot = cs.contacts().size() == 1 ? foot_of_contact[0] : -1;
  }

  ContactSet contacts;
  // Foot (0 left, 1 right) of each contact of cs, in row order.
  std::array<int, 2> foot_of_contact{-1, -1};
  ContactSpace cs;
  // The one foot in contact (−1: two contacts).
  int stance_foot = -1;
  // Active task indices and the first row of each.
  std::vector<int> active, task_row;
  int m;
  Eigen::MatrixXd J;
  Eigen::VectorXd Jdqd, xdd_ref;
  // J T (m×k; J* = J T P), Λ*⁻¹ (m×m, lower triangle), and Y = S Jᵀ (n×m) and W ((c + 6)×m) of
  // ContactSpace::taskInverseInertia, which applyNstarT reuses.
  Eigen::MatrixXd JT, LstarInv, Y, W;
  // Scratch of ContactSpace::taskInverseInertia (m).
  Eigen::VectorXi extent;
  // Λ*⁻¹ factored with diagonal pivoting, so its pivot ratio reveals a task losing rank (plain
  // Cholesky missed the straight-kneed single support by six orders of magnitude).
  Eigen::LDLT<Eigen::MatrixXd> ldlt_task;
  Eigen::VectorXd F, tmp_m;
  Eigen::VectorXd tau_task, tau_post, qdd_post;
  Eigen::VectorXd tau_proj;  // N*ᵀ (τ_post + the moment level's torque) (k)
  Eigen::VectorXd Gbar;      // Ḡ (k)
  Eigen::VectorXd g;        // stance-foot m_z functional of J̄_cᵀSᵀ (k)
  Eigen::VectorXd tmp_k;    // scratch k
  Eigen::VectorXd lambda;
  // True when lambda already holds the predicted wrench of result_.tau (distributeLoad's).
  bool lambda_current = false;
  Eigen::VectorXd mz_weights;  // the moment level's m_z = w·λ (c; see momentWeights)
  // The stance contact's normal force f_z = w·λ (c; set once) and its functional (k): for the
  // edge's yaw friction bound (FootMomentPolicy::edge_yaw_friction_m).
  Eigen::VectorXd fz_weights, g_fz;
  // True on a tick whose moment level also bounds m_z by the stance edge's yaw friction.
  bool edge_friction = false;
  // True on a tick whose mz_weights are both feet's total about the load-weighted point.
  bool mz_total = false;
  // The moment level's bound on |m_z| this tick, and the part of it the feet's couple carries in
  // double support, N·m (see momentWeights).
  double mz_bound = 0.0, mz_couple = 0.0;
  Eigen::MatrixXd Jsite;    // scratch 6×n

  // Contact i's share of the vertical load when the left foot's is share_left (0..1).
  double loadShare(int i, double share_left) const { return foot_of_contact[i] == 0 ? share_left : 1.0 - share_left; }
  // out = N*ᵀ x = x − J*ᵀ Λ* (J* Φ x) (k), with J* Φ x = J A⁻¹N_cᵀSᵀ x; x, out distinct.
  void applyNstarT(const Eigen::VectorXd& x, Eigen::VectorXd& out) {
    cs.taskAccelerationOfTorque(Y, W, x, tmp_m);
    ldlt_task.solveInPlace(tmp_m);
    out.noalias() = JT.transpose() * tmp_m;
    cs.project(out);
    out = x - out;
  }
  // out = J*ᵀ Λ* J* x (k) = P (J T)ᵀ Λ* (J T) P x, so that Φ⁻¹ N* = Φ⁻¹ − J*ᵀΛ*J*; x, out distinct.
  void applyTaskProjector(const Eigen::VectorXd& x, Eigen::VectorXd& out) {
    out = x;
    cs.project(out);
    tmp_m.noalias() = JT * out;
    ldlt_task.solveInPlace(tmp_m);
    out.noalias() = JT.transpose() * tmp_m;
    cs.project(out);
  }
};

WholeBodyController::WholeBodyController(const robot::RobotView& robot, std::vector<TaskSpec> tasks,
                                         const std::vector<ContactSet>& contact_sets,
                                         const std::array<int, 2>& sole_sites, const Eigen::VectorXd& q_nominal,
                                         const Eigen::VectorXd& torque_limit, const Eigen::VectorXd& range_margin,
                                         const Gains& gains)
    : robot_(robot),
      tasks_(std::move(tasks)),
      sole_sites_(sole_sites),
      q_nominal_(q_nominal),
      torque_limit_(torque_limit),
      range_margin_(range_margin),
      gains_(gains),
      posture_kp_(Eigen::VectorXd::Constant(robot.nu(), gains.posture_kp)),
      posture_kd_(Eigen::VectorXd::Constant(robot.nu(), gains.posture_kd)),
      n_(robot.nv()),
      k_(robot.nu()) {
  for (const ContactSet& set : contact_sets) modes_.push_back(std::make_unique<ModeWorkspace>(robot, set, tasks_));
  result_.tau = Eigen::VectorXd::Zero(k_);
  result_.task_error = Eigen::VectorXd::Zero(static_cast<int>(tasks_.size()));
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

TaskReference WholeBodyController::makeReference() const {
  TaskReference ref;
  if (!modes_.empty()) ref.contacts = modes_.front()->contacts;
  for (const TaskSpec& t : tasks_) ref.targets.push_back(makeTarget(t));
  return ref;
}

int WholeBodyController::taskIndex(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(tasks_.size()); ++i) {
    if (tasks_[i].name == name) return i;
  }
  throw std::logic_error("WholeBodyController: no task named '" + name + "'");
}

ModeWorkspace& WholeBodyController::mode(const ContactSet& contacts) const {
  for (const auto& w : modes_) {
    if (w->contacts == contacts) return *w;
  }
  throw std::logic_error("WholeBodyController: compute() asked for a contact set it was not built for");
}

const ContactSpace& WholeBodyController::contactSpace(const ContactSet& c) const { return mode(c).cs; }
int WholeBodyController::taskRows(const ContactSet& c) const { return mode(c).m; }
const Eigen::MatrixXd& WholeBodyController::taskJacobian(const ContactSet& c) const { return mode(c).J; }
const Eigen::VectorXd& WholeBodyController::taskBiasAcceleration(const ContactSet& c) const { return mode(c).Jdqd; }
const Eigen::VectorXd& WholeBodyController::taskAccelerationRef(const ContactSet& c) const { return mode(c).xdd_ref; }

Eigen::MatrixXd WholeBodyController::taskNullSpaceT(const ContactSet& c) const {
  // Column by column through the tick's own N*ᵀ application, so tests check what the tick uses.
  ModeWorkspace& w = mode(c);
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

void WholeBodyController::predictAcceleration(const ContactSet& c, const Eigen::VectorXd& tau,
                                              Eigen::VectorXd& qdd) const {
  // q̈ = q̈₀ + A⁻¹N_cᵀSᵀτ.
  ModeWorkspace& w = mode(c);
  qdd.resize(n_);
  w.cs.accelerationOfTorque(tau, qdd);
  qdd += w.cs.qddDrift();
}

void WholeBodyController::buildTasks(ModeWorkspace& w, const TaskReference& ref) {
  result_.task_error.setZero();
  for (size_t i = 0; i < w.active.size(); ++i) {
    const int t = w.active[i], r = w.task_row[i], rows = wbc::taskRows(tasks_[t]);
    result_.task_error[t] = fillTask(robot_, tasks_[t], ref.targets[t], gains_.task_kp, gains_.task_kd, w.Jsite,
                                     w.J.middleRows(r, rows), w.Jdqd.segment(r, rows), w.xdd_ref.segment(r, rows));
  }
}

void WholeBodyController::postureTorque(ModeWorkspace& w) {
  const ContactSpace& cs = w.cs;
  const mjtNum* qpos = robot_.data()->qpos;
  const Eigen::Map<const Eigen::VectorXd> q_act(qpos + robot::kBaseQposDim, k_);
  const auto qd_act = robot_.qvel().tail(k_);
  w.qdd_post = posture_kp_.cwiseProduct(q_nominal_ - q_act) - posture_kd_.cwiseProduct(qd_act);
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

void WholeBodyController::setJointPostureGains(int joint, double kp, double kd) {
  if (joint < 0 || joint >= k_ || !(kp >= 0.0) || !(kd >= 0.0))
    throw std::invalid_argument("setJointPostureGains: joint " + std::to_string(joint) + " of " + std::to_string(k_) +
                                ", kp " + std::to_string(kp) + ", kd " + std::to_string(kd) + " (need >= 0)");
  posture_kp_[joint] = kp;
  posture_kd_[joint] = kd;
}

void WholeBodyController::momentLevel(ModeWorkspace& w) {
  // Stance-foot vertical moment (eqs. 13-17): m_z = w·λ about the stance contact's site, G = g N*ᵀ.
  // w.tau_proj holds N*ᵀ τ_post already, so G τ_post = g N*ᵀ τ_post needs no N* of its own.
  const ContactSpace& cs = w.cs;
  cs.wrenchFunctional(w.mz_weights, w.g);
  // Ḡ = Φ⁻¹Gᵀ/(GΦ⁻¹Gᵀ): the dynamically consistent inverse of a torque→force map (the same
  // relation as J*ᵀ to J̄*ᵀ = Λ*J*Φ), i.e. the torque of least acceleration energy giving m̃.
  // Φ⁻¹N* = Φ⁻¹ − J*ᵀΛ*J* is symmetric and N*² = N*, so Φ⁻¹Gᵀ = Φ⁻¹gᵀ − J*ᵀΛ*J* gᵀ and
  // GΦ⁻¹Gᵀ = g Φ⁻¹Gᵀ.
  cs.applyPhiPinv(w.g, w.Gbar);  // Φ⁻¹ gᵀ
  const double gPhig = w.g.dot(w.Gbar);
  w.applyTaskProjector(w.g, w.tmp_k);
  w.Gbar -= w.tmp_k;  // Φ⁻¹ Gᵀ
  const double GPhiG = w.g.dot(w.Gbar);
  const double G_tau_post = w.g.dot(w.tau_proj);
  const double m_z_task = w.mz_weights.dot(cs.lambdaDrift()) - w.g.dot(w.tau_task);
  const double m_z_free = m_z_task - G_tau_post;
  double bound = w.mz_bound;
  if (w.edge_friction) {
    // The normal force of the same torque as m_z_free: τ_task + N*ᵀ τ_post.
    cs.wrenchFunctional(w.fz_weights, w.g_fz);
    const double f_z_free = cs.lambdaDrift()[kWrenchRowForceZ] - w.g_fz.dot(w.tau_task) - w.g_fz.dot(w.tau_proj);
    const double friction_bound = moment_policy_.edge_yaw_friction_m * std::max(f_z_free, 0.0);
    result_.edge_friction_bound = friction_bound < bound && std::abs(moment_policy_.share * m_z_free) > friction_bound;
    bound = std::min(bound, friction_bound);
  }
  const double m_d = std::clamp(moment_policy_.share * m_z_free, -bound, bound);
  result_.m_z_task = m_z_task;
  // Relative test (an absolute one depends on the body's mass and size): N* is a Φ⁻¹-orthogonal
  // projector (Φ⁻¹N* = Φ⁻¹ − J*ᵀΛ*J* is symmetric), so GΦ⁻¹Gᵀ / gΦ⁻¹gᵀ ∈ [0, 1] is the share of
  // the moment's torque authority the tasks leave. |Ḡ| grows as 1/√(GΦ⁻¹Gᵀ): below the tolerance
  // G is rounding noise and m̃ would need 1/√tol = 10⁶ times the torque it needs with no tasks.
  if (GPhiG > kMomentAuthorityTolerance * gPhig) {
    w.Gbar /= GPhiG;
    // N*ᵀ τ_null with τ_null = Ḡ m̃ + (I − Ḡ G) τ_post and N*ᵀ Ḡ = Ḡ: N*ᵀ τ_post + Ḡ (m̃ − G τ_post).
    const double m_tilde = m_z_task - m_d;
    w.tau_proj += w.Gbar * (m_tilde - G_tau_post);
  } else {
    result_.moment_level_dropped = true;
  }
}

bool WholeBodyController::momentWeights(ModeWorkspace& w, const TaskReference& ref) {
  const ContactSpace& cs = w.cs;
  w.mz_total = false;
  w.mz_bound = moment_policy_.limited ? moment_policy_.limit_Nm : std::numeric_limits<double>::infinity();
  w.mz_couple = 0.0;
  w.edge_friction = false;
  // Single support: the stance contact's m_z; the level acts when it carries a moment (a point
  // contact carries none), limited or on an edge whose yaw friction bounds it.
  if (w.stance_foot >= 0) {
    momentZWeights(robot_, cs.contacts()[0], w.mz_weights);
    w.edge_friction = cs.contacts()[0].type == ContactType::Line5 && moment_policy_.edge_yaw_friction_m > 0.0;
    return (moment_policy_.limited || w.edge_friction) && cs.contacts()[0].type != ContactType::Point3;
  }
  if (!moment_policy_.double_support) return false;
  // Double support: M = Σ_i [m_z,i + ((p_i − p_load) × f_i)_z], both feet's vertical moment about
  // the load-weighted point. Internal wrenches balance on the base, so no load distribution
  // changes M: only motion does, as in single support. The feet carry it first as a couple of
  // opposed horizontal forces, which the lighter foot's friction must hold, up to
  // C = μ_c min(s_L, s_R) m g |p_L − p_R|_xy (μ_c = kCoupleFriction, g the model's), and only the
  // rest with their own moments (distributeLoad). Limited, M is bounded by limit + C: the paper's bound at
  // touch-down and lift-off and a person's couple between. Free, only the sharing changes.
  const double share_left = std::clamp(ref.load_share_left, 0.0, 1.0);
  Eigen::Vector3d p_W_load = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) {
    const double share = w.loadShare(i, share_left);
    p_W_load += share * robot_.p_W_site(cs.contacts()[i].site);
  }
  const Eigen::Vector3d d_W_feet = robot_.p_W_site(cs.contacts()[0].site) - robot_.p_W_site(cs.contacts()[1].site);
  const double weight_N = robot_.totalMass() * std::abs(robot_.model()->opt.gravity[2]);
  w.mz_couple = kCoupleFriction * std::min(share_left, 1.0 - share_left) * weight_N * d_W_feet.head<2>().norm();
  w.mz_bound += w.mz_couple;
  for (int i = 0; i < 2; ++i) {
    const Contact& ct = cs.contacts()[i];
    const int row = cs.rowOffset(i);
    momentZWeights(robot_, ct, w.mz_weights.segment(row, contactRows(ct.type)));
    const Eigen::Vector3d d_W = robot_.p_W_site(ct.site) - p_W_load;
    w.mz_weights[row] -= d_W.y();  // (d × f)_z = d_x f_y − d_y f_x
    w.mz_weights[row + 1] += d_W.x();
  }
  w.mz_total = true;
  return moment_policy_.limited;
}

ControlStatus WholeBodyController::distributeLoad(ModeWorkspace& w, const TaskReference& ref) {
  // Internal wrenches λ = Z y balance on the base: τ = J_c,actᵀ Z y changes λ by −Z y and leaves
  // every acceleration unchanged (controller-math.md §1). Find y that moves λ toward λ_des.
  using MatrixZ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxContactRows, kMaxContactRows>;
  using VectorC = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxContactRows, 1>;
  const ContactSpace& cs = w.cs;
  const auto Z = cs.internalWrenches();
  const int c = cs.rows(), d = static_cast<int>(Z.cols());
  if (d == 0) return ControlStatus::Ok;
  cs.wrench(result_.tau, w.lambda);
  Eigen::Vector3d f_net = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) f_net += w.lambda.segment<3>(cs.rowOffset(i));
  const double share_left = std::clamp(ref.load_share_left, 0.0, 1.0);
  // Weights: forces 1/N²; moments 1/(N·m)² scaled by 1/(share + 0.05)² per foot, so a lightly
  // loaded foot (just landed, about to lift) is asked for almost no moment: its CoP stays inside.
  VectorC residual = w.lambda, weight = VectorC::Ones(c);  // residual: λ − λ_des
  for (int i = 0; i < 2; ++i) {
    const double share = w.loadShare(i, share_left);
    const int row = cs.rowOffset(i), rows = contactRows(cs.contacts()[i].type);
    residual.segment<3>(row) -= share * f_net;
    weight.segment(row + 3, rows - 3).setConstant(1.0 / ((share + 0.05) * (share + 0.05)));
  }
  const MatrixZ WZ = weight.asDiagonal() * Z;
  MatrixZ H = Z.transpose() * WZ;
  VectorC rhs = WZ.transpose() * residual;
  if (w.mz_total) {
    // Each foot's vertical moment a_i·λ to its load share of what the couple cannot carry, within
    // the policy's bound (y cannot change the total M): the penalty
    // κ (a_iᵀ(λ − Z y) − share_i clamp(sign(M) max(|M| − C, 0), ±limit))² added to the residual.
    const double M = w.mz_weights.dot(w.lambda);
    const double limit = moment_policy_.limited ? moment_policy_.limit_Nm : std::numeric_limits<double>::infinity();
    const double m_z_total = std::clamp(std::copysign(std::max(std::abs(M) - w.mz_couple, 0.0), M), -limit, limit);
    for (int i = 0; i < 2; ++i) {
      const Contact& ct = cs.contacts()[i];
      const double share = w.loadShare(i, share_left);
      VectorC a = VectorC::Zero(c);
      momentZWeights(robot_, ct, a.segment(cs.rowOffset(i), contactRows(ct.type)));
      const VectorC Zt_a = Z.transpose() * a;
      H.noalias() += kFootMomentTargetWeight * Zt_a * Zt_a.transpose();
      rhs += kFootMomentTargetWeight * (a.dot(w.lambda) - share * m_z_total) * Zt_a;
    }
  }
  // H ⪰ Zᵀ diag(min weight) Z with min weight ≥ 0.9 for finite inputs, so it fails only on a
  // non-finite load share or sole position, or on contacts absurdly far apart.
  if (!H.allFinite() || !rhs.allFinite()) return ControlStatus::NonFinite;
  const Eigen::LLT<MatrixZ> llt_H(H);  // bounded size: no allocation
  if (!wellConditioned(llt_H, ContactSpace::conditionTolerance())) return ControlStatus::SingularContact;
  const VectorC y = llt_H.solve(rhs);
  // τ_int = (J_cᵀ Z y) on the actuated joints.
  const VectorC Zy = Z * y;
  result_.tau.noalias() += cs.Jc().rightCols(k_).transpose() * Zy;
  // The internal wrenches change λ by −Z y and nothing else.
  w.lambda -= Zy;
  w.lambda_current = true;
  return ControlStatus::Ok;
}

void WholeBodyController::finishTorque(ModeWorkspace& w) {
  result_.saturated = 0;
  for (int i = 0; i < k_; ++i) {
    const double lim = torque_limit_[i];
    if (std::abs(result_.tau[i]) > lim) {
      result_.tau[i] = std::clamp(result_.tau[i], -lim, lim);
      ++result_.saturated;
    }
  }
  // Predicted contact wrench for the torque actually applied (eq. 3), per foot at its sole site:
  // the load distribution's when no torque was clipped.
  const ContactSpace& cs = w.cs;
  if (result_.saturated > 0 || !w.lambda_current) cs.wrench(result_.tau, w.lambda);
  for (auto& wr : result_.wrench_pred) wr.setZero();
  for (int i = 0; i < static_cast<int>(cs.contacts().size()); ++i) {
    const Contact& ct = cs.contacts()[i];
    const int foot = w.foot_of_contact[i];
    result_.wrench_pred[foot] = wrenchAt(robot_, ct, w.lambda.segment(cs.rowOffset(i), contactRows(ct.type)),
                                         robot_.p_W_site(sole_sites_[foot]));
  }
  result_.m_z_pred = 0.0;
  if (w.stance_foot >= 0 || w.mz_total) {
    result_.m_z_pred = w.mz_weights.dot(w.lambda);
    if (!moment_policy_.limited) result_.m_z_task = result_.m_z_pred;
  }
}

const ControlResult& WholeBodyController::compute(const TaskReference& ref) {
  ModeWorkspace& w = mode(ref.contacts);
  ContactSpace& cs = w.cs;
  w.lambda_current = false;
  result_.status = ControlStatus::Ok;
  result_.moment_level_dropped = false;
  result_.edge_friction_bound = false;
  result_.task_pivot_ratio = 0.0;
  if (!cs.compute()) {
    result_.status = ControlStatus::SingularContact;
    return result_;
  }
  buildTasks(w, ref);

  // Tasks (eqs. 5-10): J* = J Ū = J T P, Λ*⁻¹ = J* Φ J*ᵀ (from A⁻¹N_cᵀ, ContactSpace), c_x = J̇q̇ +
  // J q̈₀, F = Λ*(ẍ_ref − c_x), τ = J*ᵀF.
  cs.reduce(w.J, w.JT);
  cs.taskInverseInertia(w.J, w.Y, w.W, w.extent, w.LstarInv);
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

  postureTorque(w);
  result_.m_z_task = 0.0;
  // Task null space N*ᵀ = I − J*ᵀ J̄*ᵀ with J̄*ᵀ = Λ* J* Φ (eq. 12), applied without forming it.
  w.applyNstarT(w.tau_post, w.tau_proj);
  if (momentWeights(w, ref)) momentLevel(w);
  result_.tau = w.tau_task + w.tau_proj;

  result_.status = distributeLoad(w, ref);
  if (result_.status != ControlStatus::Ok) return result_;
  // Before the limits: clipping would turn ±∞ into ±limit and hide it (NaN would pass through).
  if (!result_.tau.allFinite()) {
    result_.status = ControlStatus::NonFinite;
    return result_;
  }
  finishTorque(w);
  return result_;
}

}  // namespace armswing::wbc
