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
  cases.push_back({"sole_pitch", {"roll", wbc::TaskKind::Orientation, -1, f.sole_site[0], -1, {1}, {}, 0,
                                  wbc::ContactType::Line5}, {}, {}});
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
      const Eigen::Vector3d omega = aa.angle() * aa.axis() / (2 * h);
      // On the task's W axes only.
      for (int i = 0; i < rows; ++i) rate[i] = omega[c.task.axes[static_cast<size_t>(i)]];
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

// An orientation task on one W axis (a rolling sole's pitch): its row is that axis's row of the
// full task, and ẍ_ref = ω̇_d + kd (ω_d − ω) + kp e on it, with the desired rates fed forward.
TEST(Tasks, OrientationOnOneAxisIsThatRowOfTheFullTask) {
  test::HumanFixture fx(5, 0.05, 0.5);
  const mjModel* m = fx.model.get();
  robot::RobotView view(m);
  view.update(fx.data->qpos, fx.data->qvel);
  const experiment::WalkFrames f = experiment::walkFrames(m);
  const wbc::TaskSpec full{"ori", wbc::TaskKind::Orientation, -1, f.sole_site[0], -1, {0, 1, 2}, {}, -1};
  const wbc::TaskSpec pitch{"roll", wbc::TaskKind::Orientation, -1, f.sole_site[0], -1, {1}, {}, 0,
                            wbc::ContactType::Line5};
  EXPECT_EQ(wbc::taskRows(pitch), 1);
  wbc::TaskTarget t_full = wbc::makeTarget(full), t_pitch = wbc::makeTarget(pitch);
  ASSERT_EQ(t_full.v.size(), 3);
  ASSERT_EQ(t_pitch.v.size(), 1);
  const Eigen::Matrix3d R_d = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) * view.R_W_site(f.sole_site[0]);
  t_full.R = t_pitch.R = R_d;
  t_pitch.v[0] = 0.7;
  t_pitch.a[0] = -2.0;
  const double kp = 400, kd = 40;
  Eigen::MatrixXd J6(6, m->nv), J3(3, m->nv), J1(1, m->nv);
  Eigen::VectorXd b3(3), x3(3), b1(1), x1(1);
  wbc::fillTask(view, full, t_full, kp, kd, J6, J3, b3, x3);
  wbc::fillTask(view, pitch, t_pitch, kp, kd, J6, J1, b1, x1);
  EXPECT_LT((J1.row(0) - J3.row(1)).norm(), 1e-12);
  EXPECT_NEAR(b1[0], b3[1], 1e-12);
  const double omega_y = J3.row(1).dot(view.qvel());
  // The full task's row is kp e_y − kd ω_y (zero desired rates); the pitch task adds the feedforward.
  EXPECT_NEAR(x1[0], x3[1] + t_pitch.a[0] + kd * t_pitch.v[0], 1e-9);
  EXPECT_NEAR(x3[1] + kd * omega_y, kp * 0.1, 1e-9);
}

// A task with a foot is active only while that foot's contact is of its type.
TEST(Tasks, ActiveOnlyWhileItsFootHasItsContactType) {
  wbc::TaskSpec roll{"roll", wbc::TaskKind::Orientation, -1, 0, -1, {1}, {}, 1, wbc::ContactType::Line5};
  wbc::TaskSpec swing{"swing", wbc::TaskKind::Position, -1, 0, -1, {0, 1, 2}, {}, 1};
  wbc::TaskSpec always{"com", wbc::TaskKind::Com, -1, -1, -1, {0, 1}, {}, -1};
  const wbc::Contact sole{wbc::ContactType::Sole6, 0}, edge{wbc::ContactType::Line5, 1}, none{};
  EXPECT_TRUE(wbc::taskActive(roll, {sole, edge}));
  EXPECT_FALSE(wbc::taskActive(roll, {sole, sole}));
  EXPECT_FALSE(wbc::taskActive(roll, {sole, none}));
  EXPECT_TRUE(wbc::taskActive(swing, {sole, none}));
  EXPECT_FALSE(wbc::taskActive(swing, {sole, edge}));
  EXPECT_TRUE(wbc::taskActive(always, {none, edge}));
  // The COM's forward row: off only in single support on an edge.
  wbc::TaskSpec com_x{"com_x", wbc::TaskKind::Com, -1, -1, -1, {0}, {}, -1, wbc::ContactType::None, true};
  EXPECT_FALSE(wbc::taskActive(com_x, {none, edge}));
  EXPECT_FALSE(wbc::taskActive(com_x, {edge, none}));
  EXPECT_TRUE(wbc::taskActive(com_x, {sole, edge}));
  EXPECT_TRUE(wbc::taskActive(com_x, {edge, edge}));
  EXPECT_TRUE(wbc::taskActive(com_x, {sole, none}));
}

}  // namespace
}  // namespace armswing
