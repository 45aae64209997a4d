// Near-singular configurations: as the knees straighten, the pelvis-height task loses rank.
// The controller must then either give torques the motors can deliver or say which matrix is
// singular (ControlStatus), never a non-finite torque reported as Ok, and never (at a straight
// knee) torques far beyond the motor limits that the clipping then hides.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <string>

#include "../support/contact_sets.hpp"
#include "../support/human_fixture.hpp"
#include "model/human_model.hpp"
#include "robot/robot_view.hpp"
#include "wbc/controller.hpp"

namespace armswing {
namespace {

using wbc::ControlStatus;

// One tick's result, with the motor limits (k, N·m) the controller was given.
struct Tick {
  wbc::ControlResult result;
  Eigen::VectorXd torque_limit_Nm;
};

// Status and torque of one tick with both legs straightened to knee angle `knee_rad` (hips
// and ankles at zero flexion), in support `s`. The controller is set up as a walk sets it up:
// the model's motor limits, arms at their nominal angles, range keeping on the arms only.
Tick tickWithKnees(double knee_rad, const std::string& s) {
  test::HumanFixture f(3, 0.0, 0.1);
  const mjModel* m = f.model.get();
  Eigen::VectorXd torque_limit(m->nu), range_margin(m->nu);
  for (int i = 0; i < m->nu; ++i) {
    const model::JointSpec& joint = f.human.joints[i];
    // The motor's symmetric ctrlrange (gear 1: N·m), what the simulator applies.
    torque_limit[i] = std::min(-m->actuator_ctrlrange[2 * i], m->actuator_ctrlrange[2 * i + 1]);
    const bool arm = joint.name.rfind("shoulder_", 0) == 0 || joint.name.rfind("elbow_", 0) == 0;
    range_margin[i] = arm ? 0.25 : 0.0;
    if (arm) f.data->qpos[7 + i] = joint.nominal_rad;
  }
  for (const char* side : {"_l", "_r"}) {
    for (const char* joint : {"hip_flex", "knee", "ankle_flex"}) {
      const int j = mj_name2id(m, mjOBJ_JOINT, (std::string(joint) + side).c_str());
      f.data->qpos[m->jnt_qposadr[j]] = std::string(joint) == "knee" ? knee_rad : 0.0;
    }
  }
  mj_forward(m, f.data.get());
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  const experiment::WalkFrames frames = experiment::walkFrames(m);
  const Eigen::VectorXd q_nom = Eigen::Map<const Eigen::VectorXd>(f.data->qpos + 7, m->nu);
  const auto ctrl = test::makePaperController(view, frames, q_nom, torque_limit, range_margin);
  ctrl->setFootMomentPolicy({true, 0.0});
  wbc::TaskReference ref = test::holdReference(*ctrl, view, frames, test::contactSetNamed(frames, s), 0.02);
  using namespace experiment;
  ref.targets[kTaskComX].x[0] += 0.01;
  ref.targets[kTaskPelvisZ].x[0] += 0.02;  // asks for more height than the legs have
  for (int task : {kTaskPelvisOri, kTaskChestOri, kTaskHeadOri, kTaskSwingOriL, kTaskSwingOriR}) {
    ref.targets[task].R.setIdentity();
  }
  return {ctrl->compute(ref), torque_limit};
}

TEST(NearSingular, StraighteningKneesGivesFiniteTorquesOrAStatus) {
  for (const std::string& s : test::kPaperContactSets) {
    // Bent knees: a regular tick.
    const Tick bent = tickWithKnees(0.3, s);
    EXPECT_EQ(bent.result.status, ControlStatus::Ok);
    EXPECT_TRUE(bent.result.tau.allFinite());
    EXPECT_GE(bent.result.task_pivot_ratio, wbc::WholeBodyController::taskPivotTolerance()) << "support " << s;
    for (double knee : {0.1, 1e-2, 1e-4, 0.0}) {
      const wbc::ControlResult& r = tickWithKnees(knee, s).result;
      EXPECT_NE(r.status, ControlStatus::NonFinite) << "knee " << knee << " support " << s;
      if (r.status == ControlStatus::Ok) {
        EXPECT_TRUE(r.tau.allFinite()) << "knee " << knee;
      }
    }
  }
}

TEST(NearSingular, StraightKneesGiveASingularStatusOrTorquesWithinTheMotorLimits) {
  for (const std::string& s : test::kPaperContactSets) {
    for (double knee : {0.0, 1e-4}) {
      const Tick t = tickWithKnees(knee, s);
      const wbc::ControlResult& r = t.result;
      SCOPED_TRACE("support " + s + " knee " + std::to_string(knee) + " task pivot ratio " +
                   std::to_string(r.task_pivot_ratio));
      const bool singular = r.status == ControlStatus::SingularContact || r.status == ControlStatus::SingularTask;
      if (singular) continue;
      ASSERT_EQ(r.status, ControlStatus::Ok);
      ASSERT_TRUE(r.tau.allFinite());
      // No joint was clipped, so τ is what the controller asked for, and it is within the limits.
      EXPECT_EQ(r.saturated, 0);
      for (int i = 0; i < r.tau.size(); ++i) EXPECT_LE(std::abs(r.tau[i]), t.torque_limit_Nm[i]) << "joint " << i;
    }
  }
}

}  // namespace
}  // namespace armswing
