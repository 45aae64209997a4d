// The arm conditions of human experiments (arms.task) on the dynamic preset: bound arms cannot
// cancel the legs' yaw, so the zero-moment walk goes on with the free walk's moment; anti-normal
// swing follows the same-side hip and raises the moment; carried hands keep the shoulders still.
// And every condition builds its tasks and ticks with every foot-moment condition.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "experiment/config.hpp"
#include "experiment/run_walk.hpp"
#include "experiment/walk_session.hpp"

namespace armswing::experiment {
namespace {

namespace fs = std::filesystem;

// A walk of the dynamic preset with `sets`, in a temporary directory removed afterwards.
RunSummary dynamicWalk(const std::string& name, const std::vector<std::string>& sets) {
  const fs::path out = fs::temp_directory_path() / ("armswing_arms_" + name + "_" + std::to_string(::getpid()));
  const RunSummary s = runWalk(loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml", sets),
                               out.string(), false);
  fs::remove_all(out);
  return s;
}

// The free walk with the arms in no task, the reference of the moment figures.
const RunSummary& freeWalk() {
  static const RunSummary s = dynamicWalk("free", {"control.foot_moment=free"});
  return s;
}

TEST(ArmConditions, BoundArmsLeaveTheZeroMomentWalkTheFreeWalksMoment) {
  const RunSummary s = dynamicWalk("bound", {"arms.task=bound", "control.foot_moment=zero"});
  ASSERT_EQ(s.status, "finished") << s.reason;
  EXPECT_LE(s.arm_swing.shoulder_range_l, 1.0);
  EXPECT_LE(s.arm_swing.shoulder_range_r, 1.0);
  // The arms cannot help: the moment stays at least half the free walk's, the level is dropped.
  ASSERT_EQ(freeWalk().status, "finished");
  EXPECT_GE(s.arm_swing.moment_z_rms, 0.5 * freeWalk().arm_swing.moment_z_rms);
  EXPECT_GT(s.moment_level_dropped_ticks, 0);
}

TEST(ArmConditions, AntiNormalSwingFollowsTheSameSideHipAndRaisesTheMoment) {
  const RunSummary s = dynamicWalk("anti_normal", {"arms.task=anti_normal", "control.foot_moment=free"});
  ASSERT_EQ(s.status, "finished") << s.reason;
  EXPECT_GE(s.arm_swing.corr_shoulder_l_hip_l, 0.8);
  EXPECT_GE(s.arm_swing.corr_shoulder_r_hip_r, 0.8);
  // 15° amplitude: a 30° range.
  EXPECT_NEAR(s.arm_swing.shoulder_range_l, 30.0, 3.0);
  ASSERT_EQ(freeWalk().status, "finished");
  EXPECT_GT(s.arm_swing.moment_z_rms, freeWalk().arm_swing.moment_z_rms);
}

TEST(ArmConditions, CarriedHandsKeepTheShouldersStill) {
  const RunSummary s = dynamicWalk("carry", {"arms.task=carry", "control.foot_moment=free"});
  ASSERT_EQ(s.status, "finished") << s.reason;
  EXPECT_LE(s.arm_swing.shoulder_range_l, 3.0);
  EXPECT_LE(s.arm_swing.shoulder_range_r, 3.0);
  EXPECT_LT(s.rms_com, 0.01);
}

TEST(ArmConditions, EveryConditionTicksWithEveryFootMomentCondition) {
  const std::string preset = std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml";
  const std::vector<std::pair<std::string, std::vector<std::string>>> conditions{
      {"none", {}}, {"bound", {"arms_bound"}}, {"anti_normal", {"arms_anti_normal"}},
      {"carry", {"carry_hand_l", "carry_hand_r"}}};
  for (const auto& [arms, task_names] : conditions) {
    for (const char* moment : {"free", "zero", "limit"}) {
      SCOPED_TRACE(arms + " " + moment);
      WalkSession session(loadConfig(preset, {"arms.task=" + arms, std::string("control.foot_moment=") + moment}));
      // The paper's tasks, then the condition's.
      const std::vector<wbc::TaskSpec>& tasks = session.controller().tasks();
      ASSERT_EQ(tasks.size(), kWalkTaskCount + task_names.size());
      for (size_t i = 0; i < task_names.size(); ++i) EXPECT_EQ(tasks[kWalkTaskCount + i].name, task_names[i]);
      // Through quiet standing into the first single support.
      while (session.tick() == SessionStatus::Running && session.record().time < 2.1) {
      }
      EXPECT_EQ(session.status(), SessionStatus::Running) << session.reason();
      EXPECT_EQ(session.record().contacts.stanceFoot(), 0);
    }
  }
}

}  // namespace
}  // namespace armswing::experiment
