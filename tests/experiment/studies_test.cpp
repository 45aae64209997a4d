// The paper's experiments end to end: `armswing reproduce` and its claims, the moment-limit
// sweep's trade-off, and that a point of a parallel sweep is byte-identical to that walk alone.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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
                     " --set control.foot_moment=limit --vary control.foot_moment_limit=0,2,5,10,20,40 --out " +
                     out.string()),
            0);
  std::ifstream f(out / "sweep.json");
  const nlohmann::json points = nlohmann::json::parse(f)["points"];
  ASSERT_EQ(points.size(), 6u);
  double last_swing = 1e9, last_moment = -1.0;
  const double swing_at_zero = points[0]["shoulder_range_left_deg"].get<double>() + points[0]["shoulder_range_right_deg"].get<double>();
  const double swing_at_40 = points[5]["shoulder_range_left_deg"].get<double>() + points[5]["shoulder_range_right_deg"].get<double>();
  EXPECT_GT(swing_at_zero, 10.0 * swing_at_40);
  for (const auto& p : points) {
    ASSERT_EQ(p["status"], "finished") << p.dump();
    const double swing = p["shoulder_range_left_deg"].get<double>() + p["shoulder_range_right_deg"].get<double>();
    const double moment = p["stance_moment_z_rms_Nm"].get<double>();
    // Non-increasing swing and non-decreasing moment (both level off once the limit exceeds the
    // free walk's peak moment); 0.05° / 0.005 N·m absorb the last digits of those plateaus.
    EXPECT_LE(swing, last_swing + 0.05) << p.dump();
    EXPECT_GE(moment, last_moment - 0.005) << p.dump();
    last_swing = swing, last_moment = moment;
  }
  fs::remove_all(out);
}

TEST(Studies, SweepPointIsByteIdenticalToTheWalkAlone) {
  const fs::path out = tempDir("sweep"), alone = tempDir("alone");
  const std::string common = "--config " + preset("dynamic") + " --set gait.steps=4 --set control.foot_moment=zero";
  ASSERT_EQ(armswing("sweep " + common + " --vary ground.friction=0.5,0.8 --out " + out.string()), 0);
  ASSERT_EQ(armswing("walk " + common + " --set ground.friction=0.8 --out " + alone.string()), 0);
  const std::string a = slurp(out / "ground.friction=0.8" / "timeseries.csv"), b = slurp(alone / "timeseries.csv");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "timeseries.csv differs between the sweep point and the walk alone";
  EXPECT_EQ(slurp(out / "ground.friction=0.8" / "config.yaml"), slurp(alone / "config.yaml"));
  fs::remove_all(out);
  fs::remove_all(alone);
}

TEST(Studies, SweepRejectsABadValueBeforeAnyWalk) {
  const fs::path out = tempDir("badsweep");
  EXPECT_EQ(armswing("sweep --config " + preset("static") + " --vary ground.friction=0.5,-2 --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
