// control.foot_moment_phases on the dynamic preset with the moment held at zero: `all` also holds
// each foot's vertical moment in double support, so the transfers' moments (up to 14 N·m with
// `single`) drop to the touch-down transient, the walk finishes and the tracking stays the same.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "experiment/config.hpp"
#include "experiment/foot_moment_policy.hpp"
#include "experiment/run_walk.hpp"

namespace armswing::experiment {
namespace {

namespace fs = std::filesystem;

// The dynamic preset's walk of 10 steps with the moment zero in `phases`; its summary.json.
nlohmann::json zeroMomentWalk(const std::string& phases, RunSummary& s) {
  const Config config = loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml",
                                   {"gait.steps=10", "control.foot_moment=zero", "control.foot_moment_phases=" + phases});
  const fs::path out = fs::temp_directory_path() / ("armswing_phases_" + phases + "_" + std::to_string(::getpid()));
  s = runWalk(config, out.string(), false);
  std::ifstream js(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  fs::remove_all(out);
  return j;
}

TEST(FootMomentPhases, KeyTakesSingleOrAllOntoThePolicy) {
  const Config c = parseConfig("control:\n  foot_moment: zero\n  foot_moment_phases: all\n", "t.yaml", {});
  EXPECT_EQ(c.control.foot_moment_phases, FootMomentPhases::All);
  EXPECT_TRUE(footMomentPolicy(c.control, 0.1, 1.0).double_support);
  EXPECT_EQ(Config{}.control.foot_moment_phases, FootMomentPhases::Single);
  EXPECT_FALSE(footMomentPolicy(Config{}.control, 0.1, 1.0).double_support);
  try {
    parseConfig("control:\n  foot_moment_phases: double\n", "t.yaml", {});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const char* part : {"control.foot_moment_phases", "double", "single", "all"})
      EXPECT_NE(msg.find(part), std::string::npos) << msg;
  }
}

TEST(FootMomentPhases, AllHoldsTheTransfersMomentWithTheSameTracking) {
  RunSummary single, all;
  const nlohmann::json j_single = zeroMomentWalk("single", single);
  const nlohmann::json j_all = zeroMomentWalk("all", all);
  ASSERT_EQ(single.status, "finished") << single.reason;
  ASSERT_EQ(all.status, "finished") << all.reason;
  const auto& m_single = j_single["steady_state"]["stance_moment_z_Nm"];
  const auto& m_all = j_all["steady_state"]["stance_moment_z_Nm"];
  // Single support is held in both; the transfers only with `all`.
  EXPECT_LT(m_single["peak"].get<double>(), 0.5);
  EXPECT_LT(m_all["peak"].get<double>(), 0.5);
  EXPECT_GT(m_single["peak_all_phases"].get<double>(), 8.0);
  EXPECT_LT(m_all["peak_all_phases"].get<double>(), 3.0);
  // The tasks come first in both: the same tracking within 10 % (or a hundredth of its bound).
  EXPECT_NEAR(all.rms_com, single.rms_com, 0.1 * single.rms_com + 1e-4);
  EXPECT_NEAR(all.rms_swing_foot, single.rms_swing_foot, 0.1 * single.rms_swing_foot + 1e-4);
  EXPECT_NEAR(all.rms_pelvis_ori, single.rms_pelvis_ori, 0.1 * single.rms_pelvis_ori + 0.01);
  EXPECT_NEAR(all.rms_chest_ori, single.rms_chest_ori, 0.1 * single.rms_chest_ori + 0.01);
  EXPECT_EQ(j_all["joint_limit_ticks"], 0);
}

}  // namespace
}  // namespace armswing::experiment
