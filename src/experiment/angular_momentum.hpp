// The vertical angular-momentum budget of a tick: how much angular momentum about the vertical
// (W z) axis through the whole-body centre of mass each body group carries (legs, arms, trunk),
// the whole body's, and the sum of the segments' absolute values (what they carry before they
// cancel). Each body b contributes
//     h_b = m_b (p_b − c) × (v_b − v_c) + R_b I_b R_bᵀ ω_b,
// p_b, v_b its centre of mass and that point's velocity, ω_b its angular velocity, R_b I_b R_bᵀ its
// inertia about its centre of mass in W, c and v_c the whole-body centre of mass and its velocity
// (all from MuJoCo's kinematics and cvel via mj_objectVelocity). The velocity relative to the COM
// makes each group's share independent of the walking speed (Herr & Popovic 2008); the whole body's
// sum is the same with or without it. N·m·s. The probe sizes its workspace once; measuring a tick
// does not allocate.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "robot/robot_view.hpp"

namespace armswing::experiment {

// The body groups of the budget.
enum BodyGroup : int {
  kGroupLegs,   // thighs, shanks, feet (and toes) of both sides
  kGroupArms,   // upper arms, forearms, hands of both sides
  kGroupTrunk,  // pelvis, torso (abdomen, chest), neck, head
  kBodyGroupCount
};

// The vertical angular momentum about the whole-body COM of one tick, W z, N·m·s.
struct AngularMomentumZ {
  // Each group's, indexed by BodyGroup.
  std::array<double, kBodyGroupCount> h_z_group{};
  // The whole body's (the groups' sum).
  double h_z_total = 0.0;
  // Σ over the bodies of |h_z,b|: the segments' momenta before they cancel.
  double h_z_abs_segments = 0.0;
  // The whole-body COM velocity (linear momentum over mass) the budget is taken relative to, W, m/s.
  Eigen::Vector3d v_W_com = Eigen::Vector3d::Zero();
};

// The group of a body named `name`, or −1 when the name is in no group (see the .cpp's table).
int bodyGroupOf(const char* name);

// Measures the budget of a tick from a robot view of the human model (model/human_model.hpp).
class AngularMomentumProbe {
 public:
  // No model: measure() must not be called.
  AngularMomentumProbe() = default;
  // Assigns every massive body of `m` to its group; throws sim::MujocoError naming a body that is
  // in no group (the groups' sum must be the whole body's).
  explicit AngularMomentumProbe(const mjModel* m);

  // The budget of the state the view was last updated with (its kinematics and cvel), into `out`.
  void measure(const robot::RobotView& robot, AngularMomentumZ& out);

 private:
  // Group of each body (index: body id), −1 for the world and massless bodies.
  std::vector<int> group_;
  // Workspace: each body's angular (rows 0-2) and COM-linear (rows 3-5) velocity, W (6 × nbody).
  Eigen::Matrix<double, 6, Eigen::Dynamic> vel_W_body_;
  // Total mass, kg.
  double total_mass_ = 0.0;
};

// The steady-state figures of the budget (see AngularMomentumTally).
struct AngularMomentumBudget {
  // RMS of each group's h_z (by BodyGroup) and of the whole body's, N·m·s.
  std::array<double, kBodyGroupCount> rms_group{};
  double rms_total = 0.0;
  // RMS of |h_legs| + |h_arms| + |h_trunk| and of Σ_b |h_z,b| (the segments'), N·m·s.
  double rms_abs_groups = 0.0, rms_abs_segments = 0.0;
  // Cancellation in Herr & Popovic's sense (2008: about 80 % about the vertical axis in people):
  // 1 − RMS(h_total) / RMS(Σ_b |h_z,b|) over the segments (the human's 15 bodies). And the same
  // between the three groups, 1 − RMS(h_total) / RMS(|h_legs| + |h_arms| + |h_trunk|), which leaves
  // out the cancellation inside a group (left leg against right leg) and so is the smaller. 0 … 1.
  double cancellation = 0.0, cancellation_groups = 0.0;
  // Samples summed.
  long samples = 0;
};

// Sums the budget over samples and gives its steady-state figures.
class AngularMomentumTally {
 public:
  // Adds one sample.
  void add(const AngularMomentumZ& h);
  // The figures so far (NaN when no sample was added).
  AngularMomentumBudget result() const;

 private:
  std::array<double, kBodyGroupCount> sum2_group_{};
  double sum2_total_ = 0.0, sum2_abs_groups_ = 0.0, sum2_abs_segments_ = 0.0;
  long count_ = 0;
};

}  // namespace armswing::experiment
