// The walk's task stack and contact sets as data: the paper's tasks (§4: horizontal COM, pelvis
// height, pelvis, chest and head orientation, swing-sole position and orientation) and the sole
// pitch of a foot rolling on its heel or toe edge, their targets from the gait plan, and the
// controller contact set of each foot phase of the schedule.
// World frame W, SI units.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "gait/gait_plan.hpp"
#include "wbc/contact.hpp"
#include "wbc/controller.hpp"
#include "wbc/task.hpp"

namespace armswing::experiment {

// The model frames the walk's tasks and contacts use (MuJoCo ids).
struct WalkFrames {
  // Sites per foot, [left, right]: sole centre, heel edge and toe edge.
  std::array<int, 2> sole_site{}, heel_site{}, toe_site{};
  // Bodies with an orientation task.
  int pelvis = -1, torso = -1, head = -1;
};

// The frames of the human model; throws sim::MujocoError if the model lacks one.
WalkFrames walkFrames(const mjModel* m);

// Indices of the walk's tasks in the stack, in row order (tasks added after them follow): the
// paper's, then the rolling soles' pitch (active only while that foot is on a heel or toe edge).
enum WalkTask : int {
  kTaskComX = 0,
  kTaskComY,
  kTaskPelvisZ,
  kTaskPelvisOri,
  kTaskChestOri,
  kTaskHeadOri,
  kTaskSwingPosL,
  kTaskSwingOriL,
  kTaskSwingPosR,
  kTaskSwingOriR,
  kTaskRollL,
  kTaskRollR,
  kWalkTaskCount
};

// The horizontal COM task error |x_d − x| (m) from the stack's errors (its x and y rows).
double comTaskError(const Eigen::VectorXd& task_error);

// The walk's tasks, indexed by WalkTask. The COM's forward row (com_x) is off in single support on
// a heel or toe edge; its lateral row (com_y) is always on. `chest_yaw_free`: the chest task holds
// only roll and pitch (W x, y), leaving its turn about W z to the null space.
std::vector<wbc::TaskSpec> walkTasks(const WalkFrames& frames, bool chest_yaw_free = false);

// What the paper's tasks hold still: the upright orientations and the hip height.
struct PaperHolds {
  // Desired orientations of pelvis, torso (chest) and head, W.
  Eigen::Matrix3d R_W_pelvis = Eigen::Matrix3d::Identity(), R_W_torso = Eigen::Matrix3d::Identity(),
                  R_W_head = Eigen::Matrix3d::Identity();
  // Pelvis height, m.
  double z_W_pelvis = 0.9;
  // True: the pelvis height follows the plan's hip height from the legs instead (hip_from_legs).
  bool hip_from_legs = false;
};

// Writes the walk tasks' targets, the contact set and the load share for one plan sample.
void fillWalkTargets(const gait::GaitSample& sample, const PaperHolds& holds, const WalkFrames& frames,
                      wbc::TaskReference& ref);

// The contact of one foot phase: none, a Line5 at the heel or toe edge, or the Sole6.
wbc::Contact contactOf(gait::FootPhase phase, const WalkFrames& frames, int foot);

// The controller contact set of a schedule.
wbc::ContactSet contactSetOf(const gait::ContactSchedule& schedule, const WalkFrames& frames);

// Every contact set a schedule can name: each foot none, heel, flat or toe, not both none (15).
std::vector<wbc::ContactSet> allContactSets(const WalkFrames& frames);

}  // namespace armswing::experiment
