// The walk's task list: control.chest_yaw=free leaves the chest's turn about W z out of its
// orientation task (roll and pitch stay), and changes no other task; the config key parses.
#include "experiment/walk_tasks.hpp"

#include <gtest/gtest.h>

#include "../support/human_fixture.hpp"
#include "experiment/config.hpp"

namespace armswing::experiment {
namespace {

TEST(WalkTasks, FreeChestYawDropsOnlyTheChestsVerticalAxis) {
  test::HumanFixture fx(5, 0.05, 0.5);
  const WalkFrames f = walkFrames(fx.model.get());
  const std::vector<wbc::TaskSpec> hold = walkTasks(f), free = walkTasks(f, true);
  ASSERT_EQ(hold.size(), free.size());
  EXPECT_EQ(hold[kTaskChestOri].axes, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(free[kTaskChestOri].axes, (std::vector<int>{0, 1}));
  EXPECT_EQ(wbc::taskRows(free[kTaskChestOri]), 2);
  for (std::size_t i = 0; i < hold.size(); ++i) {
    if (static_cast<int>(i) == kTaskChestOri) continue;
    EXPECT_EQ(hold[i].name, free[i].name);
    EXPECT_EQ(hold[i].axes, free[i].axes) << hold[i].name;
  }
  // The pelvis and head keep all three axes either way.
  EXPECT_EQ(free[kTaskPelvisOri].axes.size(), 3u);
  EXPECT_EQ(free[kTaskHeadOri].axes.size(), 3u);
}

TEST(WalkTasks, ChestYawKeyTakesHoldOrFree) {
  EXPECT_EQ(parseConfig("control:\n  chest_yaw: free\n", "t.yaml", {}).control.chest_yaw, ChestYaw::Free);
  EXPECT_EQ(Config{}.control.chest_yaw, ChestYaw::Hold);
  try {
    parseConfig("control:\n  chest_yaw: loose\n", "t.yaml", {});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("control.chest_yaw"), std::string::npos) << msg;
    EXPECT_NE(msg.find("loose"), std::string::npos) << msg;
    EXPECT_NE(msg.find("hold"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace armswing::experiment
