// Each task kind's rows against finite differences on the full human: J q̇ is the rate of the
// task's value and J̇q̇ the rate of J q̇ along the motion (q̈ = 0), and ẍ_ref follows the PD law.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "../support/human_fixture.hpp"
#include "experiment/walk_tasks.hpp"
#include "robot/robot_view.hpp"
#include "wbc/task.hpp"

namespace armswing {
namespace {

// The task's value at the view's state: a point (m, W) or, for orientation, R (as its columns).
using Value = std::function<Eigen::VectorXd(const robot::RobotView&)>;

struct KindCase {
  std::string name;
  wbc::TaskSpec task;
  wbc::TaskTarget target;
  // Value whose rate is J q̇ (orientation: unused, checked through R).
  Value value;
};

// Moves the fixture's state by dt along its velocity (q̈ = 0) and updates the view.
void moveAlong(const mjModel* m, const std::vector<mjtNum>& q0, const mjtNum* qvel, double dt, robot::RobotView& view,
               std::vector<mjtNum>& q) {
  q = q0;
  mj_integratePos(m, q.data(), qvel, dt);
  view.update(q.data(), qvel);
}

std::vector<KindCase> kindCases(const mjModel* m, const experiment::WalkFrames& f) {
  const int hand = mj_name2id(m, mjOBJ_BODY, "hand_l");
  const int elbow = mj_name2id(m, mjOBJ_JOINT, "elbow_l") - 1, shoulder = mj_name2id(m, mjOBJ_JOINT, "shoulder_rot_r") - 1;
  const Eigen::Vector3d r_d(0.3, 0.15, -0.2);
  std::vector<KindCase> cases;
  cases.push_back({"com_xy", {"com", wbc::TaskKind::Com, -1, -1, -1, {0, 1}, {}, -1}, {},
                   [](const robot::RobotView& v) { return Eigen::VectorXd(v.p_W_com().head<2>()); }});
  cases.push_back({"pelvis_z", {"pz", wbc::TaskKind::Position, f.pelvis, -1, -1, {2}, {}, -1}, {},
                   [&f](const robot::RobotView& v) { return Eigen::VectorXd(v.p_W_body(f.pelvis).tail<1>()); }});
  cases.push_back({"sole_site", {"sole", wbc::TaskKind::Position, -1, f.sole_site[0], -1, {0, 1, 2}, {}, -1}, {},
                   [&f](const robot::RobotView& v) { return Eigen::VectorXd(v.p_W_site(f.sole_site[0])); }});
  cases.push_back({"hand_in_chest", {"carry", wbc::TaskKind::Position, hand, -1, f.torso, {0, 1, 2}, {}, -1}, {},
                   [&f, hand, r_d](const robot::RobotView& v) {
                     return Eigen::VectorXd(v.p_W_body(hand) - v.p_W_body(f.torso) - v.R_W_body(f.torso) * r_d);
                   }});
  cases.push_back({"joints", {"arms", wbc::TaskKind::Joint, -1, -1, -1, {}, {elbow, shoulder}, -1}, {},
                   [elbow, shoulder](const robot::RobotView& v) {
                     return Eigen::VectorXd(Eigen::Vector2d(v.data()->qpos[7 + elbow], v.data()->qpos[7 + shoulder]));
                   }});
  cases.push_back({"torso_ori", {"chest", wbc::TaskKind::Orientation, f.torso, -1, -1, {0, 1, 2}, {}, -1}, {}, {}});
  cases.push_back({"sole_ori", {"sole_ori", wbc::TaskKind::Orientation, -1, f.sole_site[1], -1, {0, 1, 2}, {}, -1}, {}, {}});
  for (KindCase& c : cases) {
    c.target = wbc::makeTarget(c.task);
    if (c.task.relative_body >= 0) c.target.x = r_d;
  }
  return cases;
}

TEST(Tasks, RowsMatchFiniteDifferences) {
  test::HumanFixture fx(5, 0.05, 0.5);
  const mjModel* m = fx.model.get();
  robot::RobotView view(m);
  const experiment::WalkFrames f = experiment::walkFrames(m);
  const std::vector<mjtNum> q0(fx.data->qpos, fx.data->qpos + m->nq);
  const mjtNum* qvel = fx.data->qvel;
  const Eigen::Map<const Eigen::VectorXd> v(qvel, m->nv);
  const double h = 1e-6;
  std::vector<mjtNum> q;
  Eigen::MatrixXd J6(6, m->nv);
  for (const KindCase& c : kindCases(m, f)) {
    SCOPED_TRACE(c.name);
    const int rows = wbc::taskRows(c.task);
    Eigen::MatrixXd J(rows, m->nv), Jp(rows, m->nv), Jm(rows, m->nv);
    Eigen::VectorXd Jdqd(rows), xdd(rows), tmp(rows), tmp2(rows);
    view.update(q0.data(), qvel);
    wbc::fillTask(view, c.task, c.target, 0.0, 0.0, J6, J, Jdqd, xdd);
    // Rate of the value along the motion.
    Eigen::VectorXd rate(rows);
    moveAlong(m, q0, qvel, h, view, q);
    wbc::fillTask(view, c.task, c.target, 0.0, 0.0, J6, Jp, tmp, tmp2);
    const Eigen::VectorXd x_plus = c.value ? c.value(view) : Eigen::VectorXd();
    const Eigen::Matrix3d R_plus = c.task.site >= 0 ? view.R_W_site(c.task.site) : view.R_W_body(c.task.body);
    moveAlong(m, q0, qvel, -h, view, q);
    wbc::fillTask(view, c.task, c.target, 0.0, 0.0, J6, Jm, tmp, tmp2);
    if (c.value) {
      rate = (x_plus - c.value(view)) / (2 * h);
    } else {
      const Eigen::Matrix3d R_minus = c.task.site >= 0 ? view.R_W_site(c.task.site) : view.R_W_body(c.task.body);
      const Eigen::AngleAxisd aa(Eigen::Matrix3d(R_plus * R_minus.transpose()));
      rate = aa.angle() * aa.axis() / (2 * h);
    }
    EXPECT_LT((J * v - rate).norm(), 1e-6 * (1 + rate.norm())) << (J * v).transpose() << " vs " << rate.transpose();
    const Eigen::VectorXd Jdot_v = (Jp * v - Jm * v) / (2 * h);
    EXPECT_LT((Jdqd - Jdot_v).norm(), 1e-5 * (1 + Jdot_v.norm())) << Jdqd.transpose() << " vs " << Jdot_v.transpose();
  }
}

TEST(Tasks, ReferenceAccelerationIsThePdLaw) {
  test::HumanFixture fx(5, 0.05, 0.5);
  const mjModel* m = fx.model.get();
  robot::RobotView view(m);
  view.update(fx.data->qpos, fx.data->qvel);
  const experiment::WalkFrames f = experiment::walkFrames(m);
  Eigen::MatrixXd J6(6, m->nv);
  const double kp = 400, kd = 40;
  for (KindCase c : kindCases(m, f)) {
    SCOPED_TRACE(c.name);
    if (c.task.kind == wbc::TaskKind::Orientation || c.task.relative_body >= 0) continue;
    const int rows = wbc::taskRows(c.task);
    c.target.x = c.value(view) + Eigen::VectorXd::LinSpaced(rows, 0.01, 0.03);
    c.target.v = Eigen::VectorXd::LinSpaced(rows, 0.1, -0.2);
    c.target.a = Eigen::VectorXd::LinSpaced(rows, 1.0, 2.0);
    Eigen::MatrixXd J(rows, m->nv);
    Eigen::VectorXd Jdqd(rows), xdd(rows);
    const double err = wbc::fillTask(view, c.task, c.target, kp, kd, J6, J, Jdqd, xdd);
    const Eigen::VectorXd e = c.target.x - c.value(view), xd = J * view.qvel();
    EXPECT_NEAR(err, e.norm(), 1e-12);
    EXPECT_LT((xdd - (c.target.a + kd * (c.target.v - xd) + kp * e)).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace armswing
