// The paper's contact-consistent whole-body controller (eqs. 1-17; controller-math.md §§1-4):
// a task stack (wbc/task.hpp) through Φ-weighted inverses in the actuated space, the stance
// foot's vertical moment constraint in the task null space, and a weak posture level below both,
// for any contact set of wbc/contact.hpp. Tasks and contact sets are data, sized at construction.
// n = nv (6 + k), k = nu actuated joints. World frame W, SI units. compute() does not allocate.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "robot/robot_view.hpp"
#include "wbc/contact.hpp"
#include "wbc/contact_space.hpp"
#include "wbc/task.hpp"

namespace armswing::wbc {

// Task and posture gains: ẍ_ref = ẍ_d + kd (ẋ_d − ẋ) + kp (x_d − x).
struct Gains {
  // Task stiffness, 1/s²; task damping, 1/s.
  double task_kp = 400.0, task_kd = 40.0;
  // Posture stiffness, 1/s²; posture damping, 1/s.
  double posture_kp = 25.0, posture_kd = 10.0;
};

// Treatment of the stance foot's vertical (world z) reaction moment in single support and, when
// `double_support`, of both feet's vertical moments in double support.
struct FootMomentPolicy {
  // False: the moment is free (no constraint level).
  bool limited = false;
  // |m_z| bound when limited, N·m (0 = the paper's zero-moment constraint).
  double limit_Nm = 0.0;
  // Share of the moment the tasks and posture would give (m_z,free) that the foot keeps when
  // limited, 0..1: m_d = clamp(share · m_z,free, ±limit_Nm). 1 with a bound is the paper's `limit`;
  // below 1 with an infinite bound the null space cancels the rest, (1 − share) · m_z,free.
  double share = 1.0;
  // True (control.foot_moment_phases=all): each foot's own vertical moment is also held in
  // double support. The load distribution (internal wrenches, which move no acceleration) puts the
  // feet's total vertical moment M about the load-weighted point p_W_load = s_L p_W_siteL +
  // (1 − s_L) p_W_siteR (s_L: TaskReference::load_share_left) first on a couple of opposed
  // horizontal forces, as far as the lighter foot's friction carries it (C), and gives each foot its
  // load share of the rest, clamped to the bound; when limited, the moment level bounds M by
  // limit + C (WholeBodyController::momentWeights). Free, only that sharing changes. False: the
  // paper's single support only.
  bool double_support = false;
  // Yaw friction of an edge, per newton of its normal force, m: in single support on an edge
  // (Line5: heel or toe), |m_z| is also bounded by edge_yaw_friction_m × the stance foot's normal
  // force that the tasks and posture give, whatever `limited` says, so that the controller never
  // asks the edge for more yaw than its two ends' friction holds (μ w/2 for an edge of length w,
  // times a margin). 0: no such bound (the paper's flat feet never stand on an edge).
  double edge_yaw_friction_m = 0.0;
};

// What the controller is asked for on one tick (make one with WholeBodyController::makeReference).
struct TaskReference {
  // What each foot touches: one of the controller's contact sets.
  ContactSet contacts;
  // One target per task of the stack, in stack order (inactive tasks' targets are ignored).
  std::vector<TaskTarget> targets;
  // Desired share of the vertical load on the left foot when both feet are in contact (0..1).
  double load_share_left = 0.5;
};

// Why a tick could not produce torques.
//   SingularContact: Λ_c⁻¹, J_c1,base, F or C Cᵀ of the contact space (ContactSpace::compute),
//     or the double-support load-distribution normal matrix, failed its relative pivot test.
//   SingularTask: Λ*⁻¹ failed WholeBodyController::taskPivotTolerance() (a task lost rank, e.g.
//     the pelvis height with straight knees).
//   NonFinite: τ before the torque limits, or an input of the load distribution, is not finite.
enum class ControlStatus { Ok = 0, SingularContact, SingularTask, NonFinite };

// What one tick produced.
struct ControlResult {
  // Joint torques τ, k, N·m (after the torque limits).
  Eigen::VectorXd tau;
  // Predicted contact wrench per foot [f (N); m (N·m) about its sole site], W; zero when airborne.
  std::array<Eigen::Matrix<double, 6, 1>, 2> wrench_pred;
  // Stance-foot vertical moment (W z, about its contact site) of the task torque alone, and after
  // the constraint, N·m; zero unless exactly one foot is in contact, or, with
  // FootMomentPolicy::double_support and two feet in contact, both feet's total vertical moment
  // about the load-weighted point.
  double m_z_task = 0.0, m_z_pred = 0.0;
  // Error norm per task of the stack (m or rad; 0 for a task inactive this tick).
  Eigen::VectorXd task_error;
  // Number of joints whose torque was clipped to its limit this tick.
  int saturated = 0;
  // Smallest over largest pivot of Λ*⁻¹'s pivoted Cholesky (LDLT) this tick, dimensionless; 0 if
  // the contact space failed first (see taskPivotTolerance()).
  double task_pivot_ratio = 0.0;
  // True on a tick where the moment level was wanted (one foot in contact, Sole6 or Line5, or two
  // with FootMomentPolicy::double_support; policy limited, or one edge with edge_yaw_friction_m)
  // but dropped because G Φ⁻¹ Gᵀ was negligible (the torques cannot change m_z outside the tasks).
  bool moment_level_dropped = false;
  // True on a tick where the edge's yaw friction (FootMomentPolicy::edge_yaw_friction_m), not the
  // policy's own bound, held the stance moment below what the policy would give.
  bool edge_friction_bound = false;
  // Per actuated joint (k): 1 if the joint is inside its range_margin of a range limit on this
  // tick (the range-keeping spring acts on it), else 0. Filled by the posture level, so a tick
  // that returns SingularContact or SingularTask leaves the previous tick's flags.
  Eigen::VectorXi in_range_margin;
  // Ok, or why not.
  ControlStatus status = ControlStatus::Ok;
};

// Task-space quantities of one contact set, sized once (m task rows).
struct ModeWorkspace;

// The controller. Holds a reference to the robot view, which the caller updates each tick.
class WholeBodyController {
 public:
  // `tasks`: the stack, in row order. `contact_sets`: every contact set compute() will be asked
  // for (each gets its workspace now). `sole_sites` [left, right]: where each foot's predicted
  // wrench is reported. `q_nominal` (k, rad): posture targets; `torque_limit` (k, N·m): symmetric
  // bounds; `range_margin` (k, rad): within this distance of a range limit the posture level
  // pushes the joint back (0 = off; meant for joints no task holds, i.e. the arms).
  // Throws std::logic_error if a q_nominal[i] with range_margin[i] > 0 lies inside its margin
  // (below q_lo + margin or above q_hi − margin): the spring would act from the first tick on;
  // or if a contact set has no contact.
  WholeBodyController(const robot::RobotView& robot, std::vector<TaskSpec> tasks, const std::vector<ContactSet>& contact_sets,
                      const std::array<int, 2>& sole_sites, const Eigen::VectorXd& q_nominal,
                      const Eigen::VectorXd& torque_limit, const Eigen::VectorXd& range_margin, const Gains& gains);
  ~WholeBodyController();

  // Sets how the stance foot's vertical moment is treated from the next tick on.
  void setFootMomentPolicy(const FootMomentPolicy& policy) { moment_policy_ = policy; }
  // Posture stiffness (1/s²) and damping (1/s) of actuated joint `joint` (0..k−1) in place of
  // Gains::posture_kp/kd. Throws std::invalid_argument for a joint out of range or a negative gain.
  void setJointPostureGains(int joint, double kp, double kd);

  // A reference with a target sized for every task (allocates; build once, fill every tick).
  TaskReference makeReference() const;
  // One control tick for the robot's current state. Allocation-free. Throws std::logic_error for
  // a contact set the controller was not built for.
  const ControlResult& compute(const TaskReference& ref);

  // The stack, in row order.
  const std::vector<TaskSpec>& tasks() const { return tasks_; }
  // Index of the task named `name`; throws std::logic_error if there is none.
  int taskIndex(const std::string& name) const;
  // Range-keeping margin per actuated joint (k, rad; 0 = none).
  const Eigen::VectorXd& rangeMargin() const { return range_margin_; }
  // The contact space of a contact set, as of the last tick that used it (tests, diagnostics).
  const ContactSpace& contactSpace(const ContactSet& contacts) const;
  // Relative pivot tolerance of Λ*⁻¹ (m×m; LDLT pivots, see choleskyPivotRatio): a smaller ratio
  // gives SingularTask. It is the contact space's tolerance, and physically far past any motor:
  // near a rank loss (straight knees) the task torque grows as c·a/√ratio, with a the acceleration
  // asked along the weak direction (m/s²) and c ≈ 0.17 N·m/(m/s²) in double and 0.11 in single
  // support (measured at knees 1e-6…1e-3 rad, the state of tests/wbc/near_singular_test.cpp).
  // At 1e-9, a = 1 m/s² already needs 3.6e3…5.4e3 N·m, 15…22 times the strongest motor (250 N·m);
  // that motor is reached near 2e-7…5e-7. The walks of `reproduce` stay at ratios ≥ 2e-5 (single
  // support) and ≥ 2e-4 (double). Above the tolerance, torques beyond the limits are clipped and
  // counted in ControlResult::saturated.
  static constexpr double taskPivotTolerance() { return ContactSpace::conditionTolerance(); }
  // Task rows m of a contact set (the active tasks' rows).
  int taskRows(const ContactSet& contacts) const;
  // Stacked task Jacobian J (m×n), J̇q̇ (m) and commanded ẍ_ref (m) of the last tick in a set.
  const Eigen::MatrixXd& taskJacobian(const ContactSet& contacts) const;
  const Eigen::VectorXd& taskBiasAcceleration(const ContactSet& contacts) const;
  const Eigen::VectorXd& taskAccelerationRef(const ContactSet& contacts) const;
  // N*ᵀ (k×k) of the last tick in a set, formed on request (the tick applies it as factors and
  // does not form it). Allocates; for tests and diagnostics.
  Eigen::MatrixXd taskNullSpaceT(const ContactSet& contacts) const;
  // Predicted q̈ (n) for a torque τ (k) in a set, from its last tick's contact space (eq. 2).
  // Allocation-free when qdd already has size n.
  void predictAcceleration(const ContactSet& contacts, const Eigen::VectorXd& tau, Eigen::VectorXd& qdd) const;

 private:
  // The workspace of a contact set; throws std::logic_error if it was not built.
  ModeWorkspace& mode(const ContactSet& contacts) const;
  // Fills J, J̇q̇, ẍ_ref and the errors for the active tasks of a workspace.
  void buildTasks(ModeWorkspace& w, const TaskReference& ref);
  // The posture torque τ_post = Φ⁺(q̈_post − c_s) (controller-math.md §4) with range keeping.
  void postureTorque(ModeWorkspace& w);
  // The foot-moment level (eqs. 13-17) for the moment m_z = w.mz_weights·λ: adds its torque to
  // w.tau_proj, which holds N*ᵀ τ_post.
  void momentLevel(ModeWorkspace& w);
  // Fills w.mz_weights (c) with the moment level's functional for this tick and returns true when
  // the level acts: the stance contact's m_z in single support, or both feet's total m_z about the
  // load-weighted point in double support (FootMomentPolicy::double_support).
  bool momentWeights(ModeWorkspace& w, const TaskReference& ref);
  // Adds an internal-force torque that moves the load toward the desired share when both feet
  // are in contact (and, with FootMomentPolicy::double_support, each foot's vertical moment to its
  // load share of the total). Returns Ok, or why its normal matrix could not be factored (τ is
  // then unchanged).
  ControlStatus distributeLoad(ModeWorkspace& w, const TaskReference& ref);
  // Clips τ to the limits and fills the predicted wrenches.
  void finishTorque(ModeWorkspace& w);

  const robot::RobotView& robot_;
  std::vector<TaskSpec> tasks_;
  std::array<int, 2> sole_sites_;
  Eigen::VectorXd q_nominal_, torque_limit_;
  // Actuated joint ranges (rad) from the model, and the range-keeping margins (rad).
  Eigen::VectorXd q_lo_, q_hi_, range_margin_;
  // Range keeping in the posture level: stiffness (1/s²) and damping (1/s) inside the margin.
  static constexpr double kLimitStiffness = 400.0, kLimitDamping = 40.0;
  // The moment level is dropped when G Φ⁻¹ Gᵀ < this × g Φ⁻¹ gᵀ (dimensionless; see compute()).
  static constexpr double kMomentAuthorityTolerance = 1e-12;
  // Weight of each foot's vertical-moment target in the double-support load distribution with
  // FootMomentPolicy::double_support, 1/(N·m)²: 10⁶ times a loaded foot's other moment rows, so
  // the target holds to about 10⁻⁶ of the force residual (a penalty in place of a constraint).
  static constexpr double kFootMomentTargetWeight = 1e6;
  // Share of the lighter foot's vertical load its horizontal force may take for the feet's couple
  // in double support with FootMomentPolicy::double_support (a friction coefficient well inside
  // the floor's), dimensionless.
  static constexpr double kCoupleFriction = 0.2;
  Gains gains_;
  // Posture stiffness (1/s²) and damping (1/s) per actuated joint (k): Gains' unless set per joint.
  Eigen::VectorXd posture_kp_, posture_kd_;
  FootMomentPolicy moment_policy_;
  int n_, k_;
  std::vector<std::unique_ptr<ModeWorkspace>> modes_;
  ControlResult result_;
};

}  // namespace armswing::wbc
