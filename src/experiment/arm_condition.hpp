// The arm conditions of human walking experiments (arms.task), as tasks added to the walk's stack:
//   none         the paper's setting: the arms are in no task;
//   bound        shoulders and elbows held at the standing pose by one joint task (arms strapped
//                to the body, Collins et al. 2009);
//   anti_normal  shoulder flexion tracks a sinusoid in phase with the same-side hip (arm forward
//                with the same-side leg), amplitude arms.amplitude;
//   carry        each hand held at a point fixed in the chest frame, in front of the body (carrying
//                a box; the paper's §2 example of walking without arm swing).
// Angles in rad, W frame, SI units.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "experiment/config.hpp"
#include "experiment/walk_tasks.hpp"
#include "gait/gait_plan.hpp"
#include "wbc/controller.hpp"

namespace armswing::experiment {

// One walk's arm condition.
class ArmCondition {
 public:
  // `task`, `amplitude_deg`: arms.task and arms.amplitude. Throws sim::MujocoError if the model
  // lacks an arm joint or hand.
  ArmCondition(ArmTask task, double amplitude_deg, const mjModel* m);

  // Sets the arm joints of a standing pose (qpos, nq) before it is solved: the model's nominal
  // angles, or for carry the carrying pose (shoulders flexed, elbows bent, hands in front).
  void poseArms(const mjModel* m, mjtNum* qpos) const;

  // Appends this condition's tasks to `tasks` and remembers where they are. `d` holds the solved
  // standing pose (kinematics up to date): the bound angles and the carried hand points.
  void addTasks(const mjModel* m, const mjData* d, const WalkFrames& frames, std::vector<wbc::TaskSpec>& tasks);

  // Writes this condition's targets for time t (s) of the plan.
  void fillTargets(double t, const gait::GaitPlan& plan, wbc::TaskReference& ref) const;

 private:
  ArmTask task_;
  double amplitude_rad_;
  // Actuated indices: [left, right] shoulder flexion, and the eight shoulder and elbow joints.
  std::array<int, 2> shoulder_flex_{};
  std::vector<int> arm_joints_;
  // Hand bodies [left, right].
  std::array<int, 2> hand_{};
  // Index of the first added task (−1: none added), and the targets set at addTasks.
  int first_task_ = -1;
  Eigen::VectorXd q_hold_;
  std::array<Eigen::Vector3d, 2> p_torso_hand_{};
};

}  // namespace armswing::experiment
