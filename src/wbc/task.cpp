#include "wbc/task.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace armswing::wbc {

namespace {

// Small vectors of task rows (at most 3 per position task, k per joint task), kept off the heap
// up to this many rows.
using RowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 64, 1>;

// Rotation vector (axis·angle, W) that takes R to R_d: log(R_d Rᵀ).
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_d, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(R_d * R.transpose()));
  return aa.angle() * aa.axis();
}

// Skew-symmetric cross-product matrix [v]×.
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// Linear Jacobian (into J6's top rows), position and J̇q̇ of a task's frame (body origin or site).
void framePoint(const robot::RobotView& robot, const TaskSpec& task, Eigen::Ref<Eigen::MatrixXd> J6,
                Eigen::Vector3d& p, Eigen::Vector3d& bias) {
  if (task.site >= 0) {
    robot.siteJacobian(task.site, J6);
    p = robot.p_W_site(task.site);
    bias = robot.siteBiasAcceleration(task.site).head<3>();
  } else {
    robot.bodyLinearJacobian(task.body, J6.topRows<3>());
    p = robot.p_W_body(task.body);
    bias = robot.bodyBiasAcceleration(task.body).head<3>();
  }
}

// A task's rows on its W axes: J's rows picked from the 3-row Jacobian J3 (W x, y, z), J̇q̇ from
// bias (3), and ẍ_ref = ẍ_d + kd (ẋ_d − ẋ) + kp e with e3 the error on each W axis (3; only the
// task's axes are read). Returns |e| over the task's axes.
double fillAxisRows(const TaskSpec& task, const TaskTarget& target, double kp, double kd, const Eigen::VectorXd& qd,
                    const Eigen::Ref<const Eigen::MatrixXd>& J3, const Eigen::Vector3d& bias,
                    const Eigen::Vector3d& e3, Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::VectorXd> Jdqd,
                    Eigen::Ref<Eigen::VectorXd> xdd_ref) {
  const int rows = static_cast<int>(task.axes.size());
  for (int i = 0; i < rows; ++i) J.row(i) = J3.row(task.axes[i]);
  const RowVector v = J * qd;
  double err2 = 0.0;
  for (int i = 0; i < rows; ++i) {
    const int axis = task.axes[i];
    const double e = e3[axis];
    Jdqd[i] = bias[axis];
    xdd_ref[i] = target.a[i] + kd * (target.v[i] - v[i]) + kp * e;
    err2 += e * e;
  }
  return std::sqrt(err2);
}

// Rows on selected W axes of a point task: x (3, W), its Jacobian in J6's top rows and J̇q̇.
double fillAxes(const TaskSpec& task, const TaskTarget& target, double kp, double kd, const Eigen::VectorXd& qd,
                const Eigen::Vector3d& x, const Eigen::Vector3d& bias, const Eigen::Ref<const Eigen::MatrixXd>& J6,
                Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::VectorXd> Jdqd, Eigen::Ref<Eigen::VectorXd> xdd_ref) {
  Eigen::Vector3d e3 = Eigen::Vector3d::Zero();
  for (int i = 0; i < static_cast<int>(task.axes.size()); ++i) e3[task.axes[i]] = target.x[i] - x[task.axes[i]];
  return fillAxisRows(task, target, kp, kd, qd, J6.topRows<3>(), bias, e3, J, Jdqd, xdd_ref);
}

// A frame held at a point fixed in another body: x = p_frame − (p_body + R_body x_d), target 0.
double fillRelative(const robot::RobotView& robot, const TaskSpec& task, const TaskTarget& target, double kp,
                    double kd, Eigen::Ref<Eigen::MatrixXd> J6, Eigen::Ref<Eigen::MatrixXd> J,
                    Eigen::Ref<Eigen::VectorXd> Jdqd, Eigen::Ref<Eigen::VectorXd> xdd_ref) {
  const Eigen::VectorXd& qd = robot.qvel();
  Eigen::Vector3d p_frame, bias_frame;
  framePoint(robot, task, J6, p_frame, bias_frame);
  J = J6.topRows<3>();
  // The target point moves with the body: v = v_o + ω × r, a = a_o + ω̇ × r + ω × (ω × r).
  const int b = task.relative_body;
  robot.bodyLinearJacobian(b, J6.topRows<3>());
  robot.bodyAngularJacobian(b, J6.bottomRows<3>());
  const Eigen::Vector3d r = robot.R_W_body(b) * target.x.head<3>();
  J.noalias() -= J6.topRows<3>();
  J.noalias() += skew(r) * J6.bottomRows<3>();
  const Eigen::Vector3d omega = J6.bottomRows<3>() * qd;
  const Eigen::Matrix<double, 6, 1> a_body = robot.bodyBiasAcceleration(b);
  const Eigen::Vector3d a_target = a_body.head<3>() + a_body.tail<3>().cross(r) + omega.cross(omega.cross(r));
  const Eigen::Vector3d e = robot.p_W_body(b) + r - p_frame;
  const Eigen::Vector3d v = J * qd;
  Jdqd = bias_frame - a_target;
  xdd_ref = kp * e - kd * v;
  return e.norm();
}

// A body or site orientation on W axes: rotation-vector error to R_d, desired ω and ω̇ from the
// target. J6 holds the 3-row angular Jacobian before the task's rows are picked.
double fillOrientation(const robot::RobotView& robot, const TaskSpec& task, const TaskTarget& target, double kp,
                       double kd, Eigen::Ref<Eigen::MatrixXd> J6, Eigen::Ref<Eigen::MatrixXd> J,
                       Eigen::Ref<Eigen::VectorXd> Jdqd, Eigen::Ref<Eigen::VectorXd> xdd_ref) {
  Eigen::Matrix3d R;
  Eigen::Vector3d bias;
  if (task.site >= 0) {
    robot.siteJacobian(task.site, J6);
    R = robot.R_W_site(task.site);
    bias = robot.siteBiasAcceleration(task.site).tail<3>();
  } else {
    robot.bodyAngularJacobian(task.body, J6.bottomRows<3>());
    R = robot.R_W_body(task.body);
    bias = robot.bodyBiasAcceleration(task.body).tail<3>();
  }
  return fillAxisRows(task, target, kp, kd, robot.qvel(), J6.bottomRows<3>(), bias, orientationError(target.R, R), J,
                      Jdqd, xdd_ref);
}

// Actuated joint angles: one row per joint, J̇q̇ = 0.
double fillJoints(const robot::RobotView& robot, const TaskSpec& task, const TaskTarget& target, double kp, double kd,
                  Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::VectorXd> Jdqd,
                  Eigen::Ref<Eigen::VectorXd> xdd_ref) {
  J.setZero();
  Jdqd.setZero();
  double err2 = 0.0;
  for (int i = 0; i < static_cast<int>(task.joints.size()); ++i) {
    const int j = task.joints[i];
    J(i, 6 + j) = 1.0;
    const double e = target.x[i] - robot.data()->qpos[robot::kBaseQposDim + j];
    xdd_ref[i] = target.a[i] + kd * (target.v[i] - robot.qvel()[6 + j]) + kp * e;
    err2 += e * e;
  }
  return std::sqrt(err2);
}

}  // namespace

int taskRows(const TaskSpec& task) {
  switch (task.kind) {
    case TaskKind::Com: return static_cast<int>(task.axes.size());
    case TaskKind::Position: return task.relative_body >= 0 ? 3 : static_cast<int>(task.axes.size());
    case TaskKind::Orientation: return static_cast<int>(task.axes.size());
    case TaskKind::Joint: return static_cast<int>(task.joints.size());
  }
  return 0;
}

bool taskActive(const TaskSpec& task, const ContactSet& contacts) {
  if (task.off_on_single_edge) {
    const bool single = (contacts[0].type == ContactType::None) != (contacts[1].type == ContactType::None);
    if (single && (contacts[0].type == ContactType::Line5 || contacts[1].type == ContactType::Line5)) return false;
  }
  return task.foot < 0 || contacts[task.foot].type == task.foot_contact;
}

TaskTarget makeTarget(const TaskSpec& task) {
  const int rows = taskRows(task);
  TaskTarget t;
  t.x = Eigen::VectorXd::Zero(task.kind == TaskKind::Orientation ? 0 : rows);
  t.v = Eigen::VectorXd::Zero(rows);
  t.a = Eigen::VectorXd::Zero(rows);
  return t;
}

double fillTask(const robot::RobotView& robot, const TaskSpec& task, const TaskTarget& target, double kp, double kd,
                Eigen::Ref<Eigen::MatrixXd> J6, Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::VectorXd> Jdqd,
                Eigen::Ref<Eigen::VectorXd> xdd_ref) {
  switch (task.kind) {
    case TaskKind::Com:
      robot.comJacobian(J6.topRows<3>());
      return fillAxes(task, target, kp, kd, robot.qvel(), robot.p_W_com(), robot.comBiasAcceleration(), J6, J, Jdqd,
                      xdd_ref);
    case TaskKind::Position: {
      if (task.relative_body >= 0) return fillRelative(robot, task, target, kp, kd, J6, J, Jdqd, xdd_ref);
      Eigen::Vector3d p, bias;
      framePoint(robot, task, J6, p, bias);
      return fillAxes(task, target, kp, kd, robot.qvel(), p, bias, J6, J, Jdqd, xdd_ref);
    }
    case TaskKind::Orientation: return fillOrientation(robot, task, target, kp, kd, J6, J, Jdqd, xdd_ref);
    case TaskKind::Joint: return fillJoints(robot, task, target, kp, kd, J, Jdqd, xdd_ref);
  }
  return 0.0;
}

}  // namespace armswing::wbc
