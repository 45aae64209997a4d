// The paper's experiments end to end: `armswing reproduce` and its claims (exit 0 when they all
// hold, 1 when a claim fails or a walk falls), the moment-limit sweep's trade-off, and that a
// point of a parallel sweep is byte-identical to that walk alone.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <algorithm>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Exit status of `armswing <args>` (output discarded).
int armswing(const std::string& args) {
  const int raw = std::system((std::string(ARMSWING_BINARY) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

fs::path tempDir(const std::string& name) {
  return fs::temp_directory_path() / ("armswing_study_" + name + "_" + std::to_string(::getpid()));
}

std::string preset(const char* name) { return std::string(ARMSWING_SOURCE_DIR) + "/configs/" + name + ".yaml"; }

TEST(Studies, ReproduceShowsTheTradeOffAndTheSameTracking) {
  const fs::path out = tempDir("reproduce");
  ASSERT_EQ(armswing("reproduce --no-report --out " + out.string()), 0);
  std::ifstream f(out / "comparison.json");
  const nlohmann::json c = nlohmann::json::parse(f);
  for (const char* run : {"static_free", "static_zero", "dynamic_free", "dynamic_zero"}) {
    EXPECT_TRUE(fs::exists(out / run / "timeseries.csv")) << run;
  }
  // Static and dynamic walking: every claim of the paper holds.
  for (const char* gait : {"static", "dynamic"}) {
    ASSERT_GE(c[gait]["claims"].size(), 11u) << gait;
    for (const auto& claim : c[gait]["claims"]) EXPECT_TRUE(claim["pass"].get<bool>()) << gait << ' ' << claim.dump();
  }
  for (const char* gait : {"static", "dynamic"}) {
    EXPECT_EQ(c[gait]["free"]["status"], "finished") << gait;
    EXPECT_EQ(c[gait]["zero"]["status"], "finished") << gait;
  }
  fs::remove_all(out);
}

TEST(Studies, ArmSwingFallsAsTheAllowedMomentGrows) {
  const fs::path out = tempDir("limit");
  ASSERT_EQ(armswing("sweep --config " + preset("dynamic") +
                     " --set control.foot_moment=limit --vary control.foot_moment_limit=0,1,2,5,10,20,40 --out " +
                     out.string()),
            0);
  std::ifstream f(out / "study.json");
  const nlohmann::json points = nlohmann::json::parse(f)["points"];
  ASSERT_EQ(points.size(), 7u);
  // Summed range of both arms: over the whole steady state, and the median per stride.
  const auto swing = [](const nlohmann::json& p) {
    return p["shoulder_range_left_deg"].get<double>() + p["shoulder_range_right_deg"].get<double>();
  };
  const auto strideSwing = [](const nlohmann::json& p) {
    return p["shoulder_stride_range_left_deg"].get<double>() + p["shoulder_stride_range_right_deg"].get<double>();
  };
  EXPECT_GT(swing(points[0]), 10.0 * swing(points[6]));
  // M = 0 → 1 N·m: the whole-steady-state range need not fall, as the first strides swing wider
  // at M = 1 (151.9° → 151.5° with the 20° standing elbow; it rose 146.4° → 150.1° with 10°), but
  // stays within 5 %; per stride the swing falls (132.3° → 130.6°).
  EXPECT_LE(swing(points[1]), 1.05 * swing(points[0]));
  double last_swing = 1e9, last_stride = 1e9, last_moment = -1.0;
  for (size_t i = 0; i < points.size(); ++i) {
    const nlohmann::json& p = points[i];
    ASSERT_EQ(p["status"], "finished") << p.dump();
    const double moment = p["stance_moment_z_rms_Nm"].get<double>();
    // Non-increasing swing per stride at every M, and over the whole steady state from M = 1 on;
    // non-decreasing moment (all level off once the limit exceeds the free walk's peak moment);
    // 0.05° / 0.005 N·m absorb the last digits of those plateaus.
    EXPECT_LE(strideSwing(p), last_stride + 0.05) << p.dump();
    if (i >= 2) {
      EXPECT_LE(swing(p), last_swing + 0.05) << p.dump();
    }
    EXPECT_GE(moment, last_moment - 0.005) << p.dump();
    last_swing = swing(p), last_stride = strideSwing(p), last_moment = moment;
  }
  fs::remove_all(out);
}

// Writes a config folder: the shipped presets with extra YAML text appended to each.
fs::path presetsWith(const std::string& name, const std::string& static_extra, const std::string& dynamic_extra) {
  const fs::path dir = tempDir(name);
  fs::create_directories(dir);
  for (const auto& [gait, extra] : {std::pair<std::string, std::string>{"static", static_extra}, {"dynamic", dynamic_extra}}) {
    std::string text = slurp(preset(gait.c_str()));
    // Later keys of a map may not repeat earlier ones: drop the preset's posture gains if replaced.
    if (extra.find("posture_kp") != std::string::npos) {
      std::string kept;
      std::istringstream lines(text);
      for (std::string line; std::getline(lines, line);) {
        if (line.find("posture_k") == std::string::npos) kept += line + "\n";
      }
      text = kept;
    }
    std::ofstream(dir / (gait + ".yaml")) << text << extra;
  }
  return dir;
}

// The claims of one gait that fail.
std::vector<std::string> failing(const nlohmann::json& comparison, const char* gait) {
  std::vector<std::string> out;
  for (const auto& c : comparison[gait]["claims"]) {
    if (!c["pass"].get<bool>()) out.push_back(c["claim"].get<std::string>());
  }
  return out;
}

TEST(Studies, ReproduceExitsOneWhenClaimsFail) {
  // Stiff posture gains hold the arms still: the zero-moment walks cannot swing them.
  const fs::path configs = presetsWith("stiff_configs", "  posture_kp: 400\n  posture_kd: 40\n",
                                       "  posture_kp: 400\n  posture_kd: 40\n");
  const fs::path out = tempDir("stiff");
  EXPECT_EQ(armswing("reproduce --no-report --configs " + configs.string() + " --out " + out.string()), 1);
  std::ifstream f(out / "comparison.json");
  const nlohmann::json c = nlohmann::json::parse(f);
  EXPECT_FALSE(failing(c, "static").empty());
  EXPECT_FALSE(failing(c, "dynamic").empty());
  fs::remove_all(out);
  fs::remove_all(configs);
}

TEST(Studies, ReproduceExitsOneWhenAWalkFalls) {
  // The dynamic walks on ice fall; the static ones are the presets' and pass.
  const fs::path configs = presetsWith("ice_configs", "", "ground:\n  friction: 0.05\n");
  const fs::path out = tempDir("ice");
  EXPECT_EQ(armswing("reproduce --no-report --configs " + configs.string() + " --out " + out.string()), 1);
  std::ifstream f(out / "comparison.json");
  const nlohmann::json c = nlohmann::json::parse(f);
  EXPECT_TRUE(failing(c, "static").empty());
  const std::vector<std::string> dynamic = failing(c, "dynamic");
  for (const char* claim : {"free: the walk finished", "zero: the walk finished"}) {
    EXPECT_NE(std::find(dynamic.begin(), dynamic.end(), claim), dynamic.end()) << claim;
  }
  // A walk that fell before its steady state has no steady-state measures.
  EXPECT_TRUE(c["dynamic"]["zero"]["shoulder_range_left_deg"].is_null()) << c["dynamic"]["zero"].dump();
  EXPECT_EQ(c["dynamic"]["zero"]["steady_state_valid"], false);
  fs::remove_all(out);
  fs::remove_all(configs);
}

TEST(Studies, SweepPointIsByteIdenticalToTheWalkAlone) {
  const fs::path out = tempDir("sweep"), alone = tempDir("alone");
  const std::string common = "--config " + preset("dynamic") + " --set gait.steps=4 --set control.foot_moment=zero";
  ASSERT_EQ(armswing("sweep " + common + " --vary ground.friction=0.5,0.8 --out " + out.string()), 0);
  ASSERT_EQ(armswing("walk " + common + " --set ground.friction=0.8 --out " + alone.string()), 0);
  const fs::path point = out / "points" / "0001_ground.friction=0.8";
  const std::string a = slurp(point / "timeseries.csv"), b = slurp(alone / "timeseries.csv");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "timeseries.csv differs between the sweep point and the walk alone";
  EXPECT_EQ(slurp(point / "config.yaml"), slurp(alone / "config.yaml"));
  fs::remove_all(out);
  fs::remove_all(alone);
}

TEST(Studies, SweepMarksAFallAndStillSucceeds) {
  const fs::path out = tempDir("fallsweep");
  ASSERT_EQ(armswing("sweep --config " + preset("dynamic") + " --set gait.steps=6 --vary ground.friction=0.06,1 --out " +
                     out.string()),
            0);
  std::ifstream f(out / "study.json");
  const nlohmann::json points = nlohmann::json::parse(f)["points"];
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0]["status"], "fell");
  EXPECT_FALSE(points[0]["reason"].get<std::string>().empty());
  EXPECT_EQ(points[0]["steady_state_valid"], false);
  EXPECT_TRUE(points[0]["shoulder_range_left_deg"].is_null());
  EXPECT_EQ(points[1]["status"], "finished");
  EXPECT_TRUE(points[1]["shoulder_range_left_deg"].is_number());
  fs::remove_all(out);
}

TEST(Studies, SweepRejectsABadValueBeforeAnyWalk) {
  const fs::path out = tempDir("badsweep");
  EXPECT_EQ(armswing("sweep --config " + preset("static") + " --vary ground.friction=0.5,-2 --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
