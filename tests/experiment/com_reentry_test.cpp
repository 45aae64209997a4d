// The forward COM target after single support on an edge: it starts where the COM is, with its
// velocity, and returns to the plan smoothly within the blend time; nothing changes otherwise.
#include "experiment/com_reentry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../support/human_fixture.hpp"
#include "experiment/walk_tasks.hpp"

namespace armswing::experiment {
namespace {

TEST(ComReentry, ForwardTargetStartsAtTheComAndReturnsToThePlan) {
  test::HumanFixture fx(5, 0.05, 0.5);
  const mjModel* m = fx.model.get();
  robot::RobotView view(m);
  view.update(fx.data->qpos, fx.data->qvel);
  const WalkFrames f = walkFrames(m);
  const std::vector<wbc::TaskSpec> tasks = walkTasks(f);
  const wbc::TaskSpec& com_x = tasks[kTaskComX];
  const wbc::ContactSet on_toe = contactSetOf({{gait::FootPhase::Toe, gait::FootPhase::None}}, f);
  const wbc::ContactSet both = contactSetOf({{gait::FootPhase::Toe, gait::FootPhase::Heel}}, f);
  wbc::TaskReference ref;
  for (const wbc::TaskSpec& t : tasks) ref.targets.push_back(wbc::makeTarget(t));
  // The plan: 2 cm ahead of the COM, moving at 1.2 m/s.
  Eigen::MatrixXd J(3, m->nv);
  view.comJacobian(J);
  const double x = view.p_W_com().x(), v = J.row(0).dot(view.qvel());
  const auto plan = [&](wbc::TaskReference& r) {
    r.targets[kTaskComX].x[0] = x + 0.02;
    r.targets[kTaskComX].v[0] = 1.2;
    r.targets[kTaskComX].a[0] = 0.0;
  };
  ComReentry reentry(m->nv);
  // Flat or double support before any edge phase: untouched.
  ref.contacts = both;
  plan(ref);
  reentry.apply(0.0, view, com_x, kTaskComX, ref);
  EXPECT_DOUBLE_EQ(ref.targets[kTaskComX].x[0], x + 0.02);
  // On the toe alone: com_x is off, the target is not used.
  ref.contacts = on_toe;
  EXPECT_FALSE(wbc::taskActive(com_x, ref.contacts));
  reentry.apply(0.1, view, com_x, kTaskComX, ref);
  // Back on: the target is the COM's own position and velocity.
  ref.contacts = both;
  plan(ref);
  reentry.apply(0.2, view, com_x, kTaskComX, ref);
  EXPECT_NEAR(ref.targets[kTaskComX].x[0], x, 1e-12);
  EXPECT_NEAR(ref.targets[kTaskComX].v[0], v, 1e-12);
  EXPECT_NEAR(ref.targets[kTaskComX].a[0], 0.0, 1e-9);
  // On the way the offset from the plan changes smoothly (no jump from tick to tick).
  double offset_before = ref.targets[kTaskComX].x[0] - (x + 0.02);
  for (double t = 0.201; t < 0.2 + ComReentry::kBlend_s; t += 0.001) {
    plan(ref);
    reentry.apply(t, view, com_x, kTaskComX, ref);
    const double offset = ref.targets[kTaskComX].x[0] - (x + 0.02);
    EXPECT_LT(std::abs(offset - offset_before), 2e-3 * (1.0 + std::abs(v - 1.2))) << t;
    offset_before = offset;
  }
  plan(ref);
  reentry.apply(0.2 + ComReentry::kBlend_s, view, com_x, kTaskComX, ref);
  EXPECT_DOUBLE_EQ(ref.targets[kTaskComX].x[0], x + 0.02);
  EXPECT_DOUBLE_EQ(ref.targets[kTaskComX].v[0], 1.2);
  // A new run (time going back) starts clean.
  plan(ref);
  reentry.apply(0.0, view, com_x, kTaskComX, ref);
  EXPECT_DOUBLE_EQ(ref.targets[kTaskComX].x[0], x + 0.02);
}

}  // namespace
}  // namespace armswing::experiment
