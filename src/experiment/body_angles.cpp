#include "experiment/body_angles.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "model/human_model.hpp"
#include "sim/mujoco_support.hpp"

namespace armswing::experiment {

namespace {

// qpos address of a named joint; throws if the model lacks it.
int qposAddress(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (id < 0) throw sim::MujocoError("model has no joint '" + name + "'");
  return m->jnt_qposadr[id];
}

// qpos addresses of `<prefix>_l` and `<prefix>_r`.
std::array<int, 2> qposPair(const mjModel* m, const std::string& prefix) {
  return {qposAddress(m, prefix + "_l"), qposAddress(m, prefix + "_r")};
}

// Id of a named body; throws if the model lacks it.
int bodyId(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_BODY, name);
  if (id < 0) throw sim::MujocoError(std::string("model has no body '") + name + "'");
  return id;
}

// Yaw about W z of a body's x axis, rad (atan2 of its horizontal part; left turn +).
double yawOf(const Eigen::Matrix3d& R_W_body) { return std::atan2(R_W_body(1, 0), R_W_body(0, 0)); }

// Pitch of a body's x axis above the horizontal, rad (toe up + for a foot).
double pitchOf(const Eigen::Matrix3d& R_W_body) { return std::asin(std::clamp(R_W_body(2, 0), -1.0, 1.0)); }

}  // namespace

const std::array<BodyAngleName, kBodyAngleCount>& bodyAngleNames() {
  static const std::array<BodyAngleName, kBodyAngleCount> names = {{
      {"knee_flex", 0}, {"knee_flex", 1}, {"ankle_flex", 0}, {"ankle_flex", 1},
      {"foot_pitch", 0}, {"foot_pitch", 1}, {"shoulder_abd", 0}, {"shoulder_abd", 1},
      {"shoulder_rot", 0}, {"shoulder_rot", 1}, {"elbow_flex", 0}, {"elbow_flex", 1},
      {"pelvis_yaw", -1}, {"chest_yaw", -1},
  }};
  return names;
}

BodyAngleProbe::BodyAngleProbe(const mjModel* m)
    : qadr_knee_(qposPair(m, "knee")),
      qadr_ankle_(qposPair(m, "ankle_flex")),
      qadr_shoulder_add_(qposPair(m, "shoulder_add")),
      qadr_shoulder_rot_(qposPair(m, "shoulder_rot")),
      qadr_elbow_(qposPair(m, "elbow")),
      foot_body_{bodyId(m, model::names::kFootL), bodyId(m, model::names::kFootR)},
      pelvis_body_(bodyId(m, model::names::kPelvis)),
      torso_body_(bodyId(m, model::names::kTorso)) {}

void BodyAngleProbe::measure(const robot::RobotView& robot, BodyAngles& out) const {
  const mjtNum* q = robot.data()->qpos;
  for (int f = 0; f < 2; ++f) {
    out[kKneeFlexL + f] = q[qadr_knee_[f]];
    out[kAnkleFlexL + f] = q[qadr_ankle_[f]];
    out[kFootPitchL + f] = pitchOf(robot.R_W_body(foot_body_[f]));
    out[kShoulderAbdL + f] = -q[qadr_shoulder_add_[f]];
    out[kShoulderRotL + f] = q[qadr_shoulder_rot_[f]];
    out[kElbowFlexL + f] = q[qadr_elbow_[f]];
  }
  out[kPelvisYaw] = yawOf(robot.R_W_body(pelvis_body_));
  out[kChestYaw] = yawOf(robot.R_W_body(torso_body_));
}

}  // namespace armswing::experiment
