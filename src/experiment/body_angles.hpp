// The joint angles and segment orientations the log and the summary report beside the paper's
// shoulder and hip flexion: knee, ankle, foot pitch, shoulder abduction and rotation, elbow,
// pelvis and chest yaw. The qpos addresses and body ids are found once (BodyAngleProbe's
// constructor); measuring a tick reads them and does not allocate.
#pragma once

#include <mujoco/mujoco.h>

#include <array>

#include "robot/robot_view.hpp"

namespace armswing::experiment {

// Index of each angle in BodyAngles; _L/_R pairs are the left and right side.
enum BodyAngle : int {
  kKneeFlexL, kKneeFlexR,          // knee flexion (knee_l/r about +y), flexion +
  kAnkleFlexL, kAnkleFlexR,        // ankle_flex_l/r (about −y), dorsiflexion (toe up) +
  kFootPitchL, kFootPitchR,        // sole's pitch to the floor, asin(x_W_foot.z), toe up +
  kShoulderAbdL, kShoulderAbdR,    // −shoulder_add_l/r, abduction (arm away from the side) +
  kShoulderRotL, kShoulderRotR,    // shoulder_rot_l/r (about ∓z), internal rotation +
  kElbowFlexL, kElbowFlexR,        // elbow_l/r (about −y), flexion +
  kPelvisYaw,                      // pelvis body's yaw about W z, atan2 of its x axis, left turn +
  kChestYaw,                       // torso (chest) body's yaw about W z, left turn +
  kBodyAngleCount
};

// The angles of one tick, rad, indexed by BodyAngle.
using BodyAngles = std::array<double, kBodyAngleCount>;

// How the summary names an angle: the joint (e.g. "knee_flex") and its side (0 left, 1 right,
// −1 for the pelvis and chest, which have none).
struct BodyAngleName {
  const char* joint;
  int side;
};

// The summary name of each BodyAngle, in BodyAngle order.
const std::array<BodyAngleName, kBodyAngleCount>& bodyAngleNames();

// Reads the angles of a tick from a robot view of the human model (model/human_model.hpp).
class BodyAngleProbe {
 public:
  // No model: every address −1 (measure() must not be called).
  BodyAngleProbe() = default;
  // Finds the joints' qpos addresses and the feet, pelvis and torso bodies; throws
  // sim::MujocoError naming a joint or body the model lacks.
  explicit BodyAngleProbe(const mjModel* m);

  // The angles of the state the view was last updated with, rad, into `out`.
  void measure(const robot::RobotView& robot, BodyAngles& out) const;

 private:
  // qpos addresses [left, right] of knee, ankle_flex, shoulder_add, shoulder_rot, elbow.
  std::array<int, 2> qadr_knee_{-1, -1}, qadr_ankle_{-1, -1}, qadr_shoulder_add_{-1, -1},
      qadr_shoulder_rot_{-1, -1}, qadr_elbow_{-1, -1};
  // Body ids: feet [left, right], pelvis, torso.
  std::array<int, 2> foot_body_{-1, -1};
  int pelvis_body_ = -1, torso_body_ = -1;
};

}  // namespace armswing::experiment
