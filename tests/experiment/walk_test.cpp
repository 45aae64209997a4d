// Walking outcomes of the paper's presets, on the default, a small and a large body, and over
// the dynamic preset's range of step lengths: no fall, the planned distance, and the task
// tracking targets (horizontal COM and swing foot RMS ≤ 1 cm, orientations RMS ≤ 1°).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiment/config.hpp"
#include "experiment/run_walk.hpp"

namespace armswing::experiment {
namespace {

namespace fs = std::filesystem;

// One walk case: a preset plus overrides.
struct WalkCase {
  std::string name;
  std::string preset;
  std::vector<std::string> sets;
};

std::string presetPath(const std::string& preset) {
  return std::string(ARMSWING_SOURCE_DIR) + "/configs/" + preset + ".yaml";
}

class Walks : public ::testing::TestWithParam<WalkCase> {};

TEST_P(Walks, CompletesThePlanAndTracksItsTasks) {
  const WalkCase& wc = GetParam();
  const Config config = loadConfig(presetPath(wc.preset), wc.sets);
  const fs::path out = fs::temp_directory_path() / ("armswing_walk_" + wc.name + "_" + std::to_string(::getpid()));
  const RunSummary s = runWalk(config, out.string(), false);

  EXPECT_EQ(s.status, "finished") << s.reason;
  EXPECT_FALSE(s.fell);
  EXPECT_EQ(s.steps_completed, config.gait.steps);
  EXPECT_GT(s.planned_distance, 0.0);
  EXPECT_NEAR(s.distance, s.planned_distance, 0.05 * s.planned_distance);
  EXPECT_LE(s.rms_com, 0.01);
  EXPECT_LE(s.rms_swing_foot, 0.01);
  EXPECT_LE(s.rms_pelvis_ori, 1.0);
  EXPECT_LE(s.rms_chest_ori, 1.0);
  EXPECT_LE(s.rms_head_ori, 1.0);
  EXPECT_TRUE(s.warnings.empty());

  // The run directory holds what the summary says, and a log with the documented columns.
  std::ifstream js(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["steps_completed"], s.steps_completed);
  EXPECT_EQ(j["peak_torque_Nm"].size(), 26u);
  std::ifstream csv(out / "timeseries.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* col : {"time", "support", "com_x", "com_y", "com_z", "com_ref_x", "com_ref_y", "foot_l_x",
                          "foot_l_y", "foot_l_z", "foot_r_x", "foot_r_y", "foot_r_z", "pelvis_z", "shoulder_flex_l",
                          "shoulder_flex_r", "hip_flex_l", "hip_flex_r", "moment_z_l", "moment_z_r", "force_z_l",
                          "force_z_r", "err_com", "err_swing_foot", "err_pelvis_ori", "err_chest_ori",
                          "err_head_ori", "err_pelvis_z", "err_swing_ori"}) {
    EXPECT_NE(("," + header + ",").find(std::string(",") + col + ","), std::string::npos) << col;
  }
  long rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_NEAR(rows, s.sim_time / 0.01, 2.0);
  EXPECT_TRUE(fs::exists(out / "config.yaml"));
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(
    Presets, Walks,
    ::testing::Values(WalkCase{"static", "static", {}}, WalkCase{"dynamic", "dynamic", {}},
                      WalkCase{"static_small", "static", {"body.sex=female", "body.height=1.55", "body.mass=50"}},
                      WalkCase{"dynamic_small", "dynamic", {"body.sex=female", "body.height=1.55", "body.mass=50"}},
                      WalkCase{"static_large", "static", {"body.height=1.95", "body.mass=100"}},
                      WalkCase{"dynamic_large", "dynamic", {"body.height=1.95", "body.mass=100"}},
                      WalkCase{"dynamic_step_0_2", "dynamic", {"gait.step_length=0.2"}},
                      WalkCase{"dynamic_step_0_5", "dynamic", {"gait.step_length=0.5"}}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace armswing::experiment
