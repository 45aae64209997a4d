// What a walk that does not go to plan reports: a fall before the steady state leaves the
// steady-state measures null with a reason and the time it reached; a plan whose centre of
// pressure leaves the feet is not walked (exit 1, status "infeasible") unless --force.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/run_armswing.hpp"
#include "experiment/config.hpp"
#include "experiment/run_walk.hpp"

namespace armswing::experiment {
namespace {

namespace fs = std::filesystem;

std::string preset(const std::string& name) { return std::string(ARMSWING_SOURCE_DIR) + "/configs/" + name + ".yaml"; }

fs::path tempOut(const std::string& name) {
  return fs::temp_directory_path() / ("armswing_outcome_" + name + "_" + std::to_string(::getpid()));
}

nlohmann::json summaryOf(const fs::path& dir) {
  std::ifstream f(dir / "summary.json");
  return nlohmann::json::parse(f);
}

// Output (stdout + stderr) and exit status of `armswing <args>`.
test::CommandResult armswing(const std::string& args) { return test::runArmswing(args); }

TEST(Outcomes, AFallBeforeTheSteadyStateHasNullMeasuresAndItsTime) {
  const fs::path out = tempOut("ice");
  const RunSummary s = runWalk(loadConfig(preset("dynamic"), {"gait.steps=6", "ground.friction=0.06"}), out.string(), false);
  ASSERT_EQ(s.status, "fell") << s.reason;
  EXPECT_FALSE(s.arm_swing.steady_valid);
  const nlohmann::json j = summaryOf(out);
  const nlohmann::json& ss = j["steady_state"];
  EXPECT_EQ(ss["valid"], false);
  EXPECT_NE(ss["reason"].get<std::string>().find("fell"), std::string::npos) << ss.dump();
  for (const char* side : {"left", "right"}) {
    EXPECT_TRUE(ss["shoulder_flex_range_deg"][side].is_null()) << ss.dump();
    EXPECT_TRUE(ss["shoulder_flex_range_per_stride_deg"][side].is_null()) << ss.dump();
  }
  EXPECT_TRUE(ss["corr_shoulder_left_right"].is_null());
  EXPECT_TRUE(ss["stance_moment_z_Nm"]["rms"].is_null());
  // The time reached is the fall's, and the log ends there.
  EXPECT_GT(j["sim_time"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["sim_time"].get<double>(), j["fall_time"].get<double>());
  std::ifstream csv(out / "timeseries.csv");
  std::string line, last;
  while (std::getline(csv, line)) last = line;
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), j["sim_time"].get<double>(), 0.011);
  fs::remove_all(out);
}

TEST(Outcomes, AWalkMujocoResetsReportsTheTimeItReached) {
  // On friction 0.04 the static zero-moment walk's feet slide until MuJoCo finds the state
  // unstable and resets its data (time 0): the summary must keep the time the walk reached. (Which
  // slippery walk ends this way rather than in a fall moves with the last bits of the torques; the
  // dynamic walks at 0.02-0.08 now fall.)
  const fs::path out = tempOut("reset");
  const RunSummary s = runWalk(loadConfig(preset("static"), {"ground.friction=0.04", "control.foot_moment=zero"}),
                               out.string(), false);
  ASSERT_EQ(s.status, "failed") << s.reason;
  ASSERT_NE(s.reason.find("MuJoCo"), std::string::npos) << s.reason;
  EXPECT_GT(s.sim_time, 2.0) << s.reason;
  EXPECT_NE(s.reason.find(std::to_string(s.sim_time).substr(0, 4)), std::string::npos) << s.sim_time << " " << s.reason;
  EXPECT_TRUE(summaryOf(out)["steady_state"]["shoulder_flex_range_deg"]["left"].is_null());
  fs::remove_all(out);
}

TEST(Outcomes, AFinishedWalkHasValidMeasuresPerStrideToo) {
  const fs::path out = tempOut("finished");
  const RunSummary s = runWalk(loadConfig(preset("dynamic"), {"gait.steps=8"}), out.string(), false);
  ASSERT_EQ(s.status, "finished") << s.reason;
  const nlohmann::json ss = summaryOf(out)["steady_state"];
  EXPECT_EQ(ss["valid"], true);
  EXPECT_EQ(ss["reason"], "");
  // Steps 3 … 6: two whole strides; a stride's range cannot exceed the whole steady state's.
  EXPECT_EQ(ss["shoulder_flex_range_per_stride_deg"]["strides"], 2);
  for (const char* side : {"left", "right"}) {
    const double stride = ss["shoulder_flex_range_per_stride_deg"][side].get<double>();
    EXPECT_GT(stride, 0.0);
    EXPECT_LE(stride, ss["shoulder_flex_range_deg"][side].get<double>() + 1e-12);
  }
  fs::remove_all(out);
}

TEST(Outcomes, AWalkTooShortForASteadyStateSaysSo) {
  const fs::path out = tempOut("short");
  const RunSummary s = runWalk(loadConfig(preset("dynamic"), {"gait.steps=3"}), out.string(), false);
  ASSERT_EQ(s.status, "finished") << s.reason;
  const nlohmann::json ss = summaryOf(out)["steady_state"];
  EXPECT_EQ(ss["valid"], false);
  EXPECT_NE(ss["reason"].get<std::string>().find("no steady state"), std::string::npos) << ss.dump();
  EXPECT_TRUE(ss["shoulder_flex_range_deg"]["left"].is_null());
  fs::remove_all(out);
}

TEST(Outcomes, AnInfeasiblePlanIsNotWalkedUnlessForced) {
  // 0.45 m steps every 0.4 s: the dry run's centre of pressure leaves the stance sole.
  const fs::path out = tempOut("fast_steps");
  const std::string walk = "walk --config " + preset("dynamic") +
                           " --set gait.steps=6 --set gait.step_length=0.45 --set gait.half_period=0.4 --out " +
                           out.string();
  const auto [text, status] = armswing(walk);
  EXPECT_EQ(status, 1) << text;
  for (const char* words : {"infeasible", "cannot be walked", "outside the stance sole", "gait.step_length", "--force"}) {
    EXPECT_NE(text.find(words), std::string::npos) << words << "\n" << text;
  }
  const nlohmann::json j = summaryOf(out);
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_GT(j["plan"]["cop_outside_support_max_m"].get<double>(), j["plan"]["cop_outside_tolerance_m"].get<double>());
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(out / "config.yaml"));

  // With --force it walks (and falls within the first steps, as the check said it would).
  const auto [forced_text, forced_status] = armswing(walk + " --force");
  EXPECT_EQ(forced_status, 1) << forced_text;
  const nlohmann::json f = summaryOf(out);
  EXPECT_EQ(f["status"], "fell") << forced_text;
  EXPECT_EQ(f["plan"]["walked_with_force"], true);
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  fs::remove_all(out);
}

TEST(Outcomes, APlanWhoseDryRunStopsIsInfeasible) {
  // 0.52 m steps every 0.4 s: the controller's dry run of the plan reaches a singular task.
  const fs::path out = tempOut("dry_run_stops");
  const auto [text, status] = armswing("walk --config " + preset("dynamic") +
                                       " --set gait.steps=6 --set gait.step_length=0.52 --set gait.half_period=0.4 --out " +
                                       out.string());
  EXPECT_EQ(status, 1) << text;
  EXPECT_NE(text.find("dry run of it stopped: singular"), std::string::npos) << text;
  const nlohmann::json j = summaryOf(out);
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_FALSE(j["plan"]["dry_run_failure"].get<std::string>().empty());
  // A dry run that stopped has no CoP error to offer (it would have looked "better" before).
  EXPECT_TRUE(j["plan"]["cop_error_max_m"].is_null());
  fs::remove_all(out);
}

}  // namespace
}  // namespace armswing::experiment
