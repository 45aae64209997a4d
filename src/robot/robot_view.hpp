// A read-only view of one MuJoCo model: given (qpos, qvel) it exposes the joint-space inertia A,
// the bias b + g, frame/COM Jacobians and their J̇q̇ terms, and frame poses. It owns one mjData
// used as a workspace; every buffer is sized at construction, so update() and the queries do not
// allocate. World frame W (MuJoCo's), SI units; n = model nv.
// The workspace computes no contacts or constraints, so it is made from a private copy of the
// model with no constraint capacity (njmax = nconmax = 0) and a small stack: the simulator's
// constraint buffers and stack (about 11 MB) would be allocated and cleared for nothing. Physics
// fields are unchanged.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace armswing::robot {

// qpos entries of the free-floating base (position 3, quaternion 4); the actuated hinges follow,
// so actuated joint i is qpos[kBaseQposDim + i] (and qvel[6 + i]).
inline constexpr int kBaseQposDim = 7;

// Row-major 3×n buffer, the layout mj_jac* writes.
using Jac3 = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

// Kinematics and dynamics of one model at one state.
class RobotView {
 public:
  // Creates the workspace for model `m` (copied; `m` need not outlive the view).
  explicit RobotView(const mjModel* m);
  ~RobotView();
  RobotView(const RobotView&) = delete;
  RobotView& operator=(const RobotView&) = delete;

  // Recomputes everything for the state qpos (nq), qvel (nv). Allocation-free.
  void update(const mjtNum* qpos, const mjtNum* qvel);
  // The same state and quantities taken from `d`, data of the view's model after mj_step1 (or
  // mj_forward): its kinematics, COM, qM, qM's factor and qfrc_bias are copied, not recomputed;
  // only the J̇q̇ accelerations (q̈ = 0, no contact forces) and the dense A are formed here. Every
  // query then answers exactly as after update(d->qpos, d->qvel). Allocation-free.
  void updateFromStep(const mjData* d);

  // Number of generalized velocities n (6 floating-base + actuated).
  int nv() const { return m_->nv; }
  // Number of actuated joints k (= nu; actuator i drives dof 6 + i).
  int nu() const { return m_->nu; }
  // The view's copy of the model (same physics; no constraint capacity).
  const mjModel* model() const { return m_; }
  // Stack size of the workspace, in mjtNums: kStackPerDof2 · n², ample for the smooth dynamics
  // and Jacobians (which use O(n · nbody)).
  static constexpr int kStackPerDof2 = 64;
  // The workspace data after update() (kinematics, qM factorized, qfrc_bias).
  const mjData* data() const { return d_; }

  // Joint-space inertia A, n×n, symmetric positive definite.
  const Eigen::MatrixXd& A() const { return A_; }
  // Coriolis/centrifugal + gravity b + g, n (MuJoCo qfrc_bias).
  const Eigen::VectorXd& bias() const { return bias_; }
  // Generalized velocity q̇ of the last update, n.
  const Eigen::VectorXd& qvel() const { return qvel_; }

  // X = A⁻¹ Y for an n×c column-major Y, using MuJoCo's sparse LDLᵀ factor. Allocation-free.
  void solveA(Eigen::Ref<Eigen::MatrixXd> X, const Eigen::Ref<const Eigen::MatrixXd>& Y) const;
  // Half of that solve: X = D^(-1/2) L⁻ᵀ Y with A = Lᵀ D L (MuJoCo's factor), so that
  // X₁ᵀ X₂ = Y₁ᵀ A⁻¹ Y₂ at half the cost of a solve. n×c, column-major. Allocation-free.
  // mj_solveM2's arithmetic in its order, column by column, skipping zero entries (a contact
  // Jacobian's column is zero off its leg and the base), so the result is the same bit for bit.
  // X and Y may be the same matrix.
  void solveAHalf(Eigen::Ref<Eigen::MatrixXd> X, const Eigen::Ref<const Eigen::MatrixXd>& Y) const;
  // The transposed half, in place: x ← L⁻¹ D^(-1/2) x (n), so that A⁻¹ y is this applied to
  // solveAHalf's D^(-1/2) L⁻ᵀ y (mj_solveM's second half, in its order). Allocation-free.
  void solveAHalfTransposed(Eigen::Ref<Eigen::VectorXd> x) const;

  // Linear (rows 0-2) and angular (rows 3-5) Jacobian of a site, W, 6×n.
  void siteJacobian(int site_id, Eigen::Ref<Eigen::MatrixXd> J_W_site) const;
  // Angular Jacobian of a body frame, W, 3×n.
  void bodyAngularJacobian(int body_id, Eigen::Ref<Eigen::MatrixXd> J_W_body) const;
  // Linear Jacobian of a body frame origin, W, 3×n.
  void bodyLinearJacobian(int body_id, Eigen::Ref<Eigen::MatrixXd> J_W_body) const;
  // Linear Jacobian of the whole-body centre of mass, W, 3×n.
  void comJacobian(Eigen::Ref<Eigen::MatrixXd> J_W_com) const;

  // J̇q̇ of a site: linear (0-2, m/s²) and angular (3-5, rad/s²), W.
  Eigen::Matrix<double, 6, 1> siteBiasAcceleration(int site_id) const;
  // J̇q̇ of a body frame: linear (0-2) at its origin and angular (3-5), W.
  Eigen::Matrix<double, 6, 1> bodyBiasAcceleration(int body_id) const;
  // J̇q̇ of the whole-body centre of mass, W, m/s².
  Eigen::Vector3d comBiasAcceleration() const;

  // Site position, W, m.
  Eigen::Vector3d p_W_site(int site_id) const;
  // Site orientation (columns: site axes in W).
  Eigen::Matrix3d R_W_site(int site_id) const;
  // Body frame origin, W, m.
  Eigen::Vector3d p_W_body(int body_id) const;
  // Body frame orientation.
  Eigen::Matrix3d R_W_body(int body_id) const;
  // Whole-body centre of mass, W, m.
  Eigen::Vector3d p_W_com() const;
  // Total mass, kg.
  double totalMass() const { return total_mass_; }

 private:
  // From the workspace's kinematics, COM, factored qM and qfrc_bias: the body accelerations at
  // q̈ = 0 (J̇q̇ queries), the dense A, the bias and q̇ copies.
  void finishUpdate();
  // Point acceleration bias (q̈ = 0, gravity removed) of an object, [lin; ang], W.
  Eigen::Matrix<double, 6, 1> objectBiasAcceleration(int objtype, int objid) const;

  mjModel* m_;
  mjData* d_;
  Eigen::MatrixXd A_;
  Eigen::VectorXd bias_;
  Eigen::VectorXd qvel_;
  mutable Jac3 jacp_, jacr_;
  // Ancestors of each dof i in MuJoCo's factor (none for a simple dof), nearest first: dof
  // anc_dof_[r] at qLD[anc_adr_[r]] for r in [anc_first_[i], anc_first_[i + 1]).
  std::vector<int> anc_first_, anc_dof_, anc_adr_;
  // What jacp_ and jacr_ hold: the site jac_site_'s Jacobian (−1: none of a site); the tasks of
  // one tick ask for a sole's Jacobian twice (its position and its orientation task).
  mutable int jac_site_ = -1;
  // The whole-body COM Jacobian (3×n, W) once formed since the last update (com_x and com_y ask).
  mutable Eigen::Matrix<double, 3, Eigen::Dynamic> com_jac_;
  mutable bool com_jac_valid_ = false;
  // The COM's J̇q̇ (W, m/s²) once formed since the last update.
  mutable Eigen::Vector3d com_bias_;
  mutable bool com_bias_valid_ = false;
  // The last objectBiasAcceleration's object (type, id; −1: none) and result, [lin; ang], W.
  mutable int bias_objtype_ = -1, bias_objid_ = -1;
  mutable Eigen::Matrix<double, 6, 1> bias_acc_;
  double total_mass_ = 0.0;
  // Each body's subtree mass over the whole body's, for the COM Jacobian.
  std::vector<double> subtree_share_;
};

}  // namespace armswing::robot
