// One operational-space task of the stack, as data: its kind, frame or joints, rows, when it is
// active, and how it fills its rows of the stacked J, J̇q̇ and ẍ_ref (controller-math.md §3).
// World frame W, SI units; n = nv, k = nu.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "robot/robot_view.hpp"
#include "wbc/contact.hpp"

namespace armswing::wbc {

// What a task controls.
//   Com          the whole-body COM, on the W axes `axes`;
//   Position     a body origin or site, on the W axes `axes`; with `relative_body` ≥ 0 it holds
//                the frame at a point fixed in that body (all three W axes);
//   Orientation  a body or site frame, on the W axes `axes` of the rotation vector (rad);
//   Joint        actuated joints `joints` (one row each, rad).
enum class TaskKind { Com, Position, Orientation, Joint };

// One task.
struct TaskSpec {
  // Name in messages and logs.
  std::string name;
  // What it controls.
  TaskKind kind = TaskKind::Com;
  // Position, Orientation: the body (when site < 0) or the site whose frame it controls.
  int body = -1, site = -1;
  // Position: the body whose frame carries the target point (−1: the target is in W).
  int relative_body = -1;
  // Com, Position, Orientation: the W axes it controls (0 x, 1 y, 2 z), in row order.
  std::vector<int> axes{0, 1, 2};
  // Joint: the actuated joint indices it controls, in row order.
  std::vector<int> joints;
  // −1: active in every contact set; 0 (left) or 1 (right): only while that foot's contact is of
  // type `foot_contact` (None: a swing-foot task; Line5: while the foot rolls on an edge).
  int foot = -1;
  // The contact type of `foot` in which the task is active.
  ContactType foot_contact = ContactType::None;
  // True: inactive in single support on a heel or toe edge, where the CoP is pinned to the edge and
  // motion along the foot cannot be steered (the body falls over the edge as a pendulum).
  bool off_on_single_edge = false;
};

// Rows of a task: axes (Com, Position, Orientation; 3 for a relative Position) or joints (Joint).
int taskRows(const TaskSpec& task);

// True if the task is active in contact set `contacts`.
bool taskActive(const TaskSpec& task, const ContactSet& contacts);

// A task's desired trajectory for one tick.
struct TaskTarget {
  // Com, Position, Joint: x_d, ẋ_d, ẍ_d (rows; m or rad and their rates). Position relative to a
  // body: x_d is the target point in that body's frame (3, m); ẋ_d and ẍ_d are unused (zero).
  Eigen::VectorXd x, v, a;
  // Orientation: R_d; v and a then hold the desired ω and ω̇ on the task's axes (rad/s, rad/s²).
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};

// A target sized for the task (zero x, v, a; identity R).
TaskTarget makeTarget(const TaskSpec& task);

// Writes the task's rows: J (rows×n), J̇q̇ (rows) and ẍ_ref = ẍ_d + kd (ẋ_d − ẋ) + kp (x_d − x)
// (rows; orientation: ω̇_d + kd (ω_d − ω) + kp e on its axes). Returns the norm of the error (m or rad). `J6` is 6×n scratch.
// Allocation-free.
double fillTask(const robot::RobotView& robot, const TaskSpec& task, const TaskTarget& target, double kp, double kd,
                Eigen::Ref<Eigen::MatrixXd> J6, Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::VectorXd> Jdqd,
                Eigen::Ref<Eigen::VectorXd> xdd_ref);

}  // namespace armswing::wbc
