// The simulated world: the MuJoCo model and data of human + floor, floor friction, stepping,
// per-foot contact wrenches measured from the simulator's contacts (controller-math.md §6),
// and fall detection. World frame W, SI units.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "sim/mujoco_support.hpp"

namespace armswing::sim {

// Settings of the world that are not the body.
struct WorldOptions {
  // Floor Coulomb friction coefficient (sliding).
  double friction = 1.0;
  // Physics period, s.
  double timestep = 0.001;
  // A floor patch of another friction along x: friction (negative = no patch), near edge x (m),
  // length (m). The floor is then three abutting boxes; a foot across a seam touches both.
  double patch_friction = -1.0, patch_start = 1.0, patch_length = 0.5;

  // The friction coefficient the feet get: MuJoCo mixes two geoms' friction by their maximum, so
  // the feet carry the lowest ground friction, the floor's or (with a patch) the patch's.
  double feetFriction() const;
};

// The ground's wrench on one foot, summed over its contacts.
struct FootWrench {
  // Force on the foot, W, N.
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
  // Moment on the foot about its sole centre, W, N·m.
  Eigen::Vector3d m_W_sole = Eigen::Vector3d::Zero();
  // Centre of pressure on the floor, W, m (the sole centre when unloaded).
  Eigen::Vector3d p_W_cop = Eigen::Vector3d::Zero();
  // Free (vertical) moment about the centre of pressure, N·m: M_z(o) − ((p_cop − o) × f)_z.
  double m_z_free = 0.0;
  // Number of contact points.
  int contacts = 0;
};

// Why a walk was judged a fall, or not.
struct FallCheck {
  // True when fallen.
  bool fell = false;
  // Human-readable reason, empty when not fallen.
  std::string reason;
};

// Human + floor in MuJoCo.
class World {
 public:
  // Takes ownership of the compiled model and applies the options. Names come from model/.
  World(ModelPtr model, const WorldOptions& options);

  // The MuJoCo model (the controller's model too).
  const mjModel* model() const { return model_.get(); }
  // The feet's friction coefficient (WorldOptions::feetFriction).
  double feetFriction() const { return feet_friction_; }
  // The simulation state.
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }

  // Applies joint torques (k, N·m) and advances one timestep (mj_step). Returns false, with the
  // reason in `error`, if MuJoCo found the state unstable (it then resets its data, so the run
  // must end).
  bool step(const Eigen::VectorXd& tau, std::string& error);
  // First half of the same step (mj_step1): everything that depends on the state alone (kinematics,
  // COM, qM and its factor, bias forces, contacts), which a controller may read before it chooses
  // the torques. Returns false, with the reason in `error`, as step() does.
  bool beginStep(std::string& error);
  // Second half (mj_step2): applies joint torques (k, N·m), solves the contacts and integrates.
  // beginStep() then finishStep() is mj_step with the Euler integrator (the model's). Returns
  // false, with the reason in `error`, as step() does.
  bool finishStep(const Eigen::VectorXd& tau, std::string& error);

  // Measured ground wrench on [left, right] foot from the current contacts.
  std::array<FootWrench, 2> measureFeet() const;

  // Joints currently pressed against their range limit (forces the controller does not model).
  int activeJointLimits() const;

  // Fall test: any floor contact by a geom other than a foot, or the pelvis more than
  // `max_drop_m` below `z_ref_pelvis`.
  FallCheck checkFall(double z_ref_pelvis, double max_drop_m = 0.15) const;

  // Site ids of the soles [left, right]; geom ids of the foot boxes.
  const std::array<int, 2>& soleSites() const { return sole_site_; }
  const std::array<int, 2>& footGeoms() const { return foot_geom_; }

 private:
  // Runs one MuJoCo stage function and reports whether it raised a bad qpos/qvel/qacc/ctrl warning
  // (false, with the reason in `error`).
  bool runChecked(void (*stage)(const mjModel*, mjData*), std::string& error);

  ModelPtr model_;
  DataPtr data_;
  std::array<int, 2> sole_site_{}, foot_geom_{};
  int floor_geom_ = -1, pelvis_body_ = -1;
  double feet_friction_ = 1.0;
  // Every geom that can be the ground: plane, box before, patch box, box after.
  std::array<int, 4> ground_geoms_{};
};

}  // namespace armswing::sim
