// The plan cache: keys that ignore exactly the plan-free keys, bit-exact storage, files that are
// refused rather than trusted, and a walk that reuses a plan walking exactly as one that planned.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiment/config.hpp"
#include "experiment/config_registry.hpp"
#include "experiment/plan_cache.hpp"
#include "experiment/run_walk.hpp"

namespace armswing::experiment {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the temporary directory.
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("armswing_plan_cache_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// A file's bytes.
std::string bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST(PlanCache, KeyIgnoresExactlyThePlanFreeKeys) {
  const Config base;
  const std::string key = planCacheKey(base);
  // Each plan-free key, set away from its default, keeps the key.
  const std::vector<std::string> plan_free_sets = {
      "ground.friction=0.3", "ground.patch_friction=0.2", "ground.patch_start=1.5", "ground.patch_length=0.5",
      "perturb.force=40", "perturb.direction=left", "perturb.time=3", "perturb.duration=0.2", "perturb.body=pelvis",
      "control.foot_moment=zero", "control.foot_moment_limit=3", "control.foot_moment_share=0.2",
      "control.foot_moment_phases=all", "control.edge_friction=0.3", "control.shoulder_flex_kp=4", "control.shoulder_kp=100",
      "control.elbow_kp=50"};
  EXPECT_EQ(plan_free_sets.size(), kPlanFreeKeys.size());
  for (const std::string& set : plan_free_sets) EXPECT_EQ(planCacheKey(loadConfig("", {set})), key) << set;
  // Every other key changes it.
  for (const char* set : {"body.height=1.8", "gait.step_length=0.25", "gait.steps=6", "sim.timestep=0.002",
                                 "control.task_kp=300", "control.posture_kp=30", "control.chest_yaw=free", "arms.task=bound"})
    EXPECT_NE(planCacheKey(loadConfig("", {set})), key) << set;
  // The key names every key but the plan-free ones, and the executable.
  for (const std::string& name : configKeyNames()) {
    const bool plan_free = std::find(kPlanFreeKeys.begin(), kPlanFreeKeys.end(), name) != kPlanFreeKeys.end();
    if (!plan_free) {
      EXPECT_NE(key.find(config_registry::leafOf(name) + ":"), std::string::npos) << name;
    }
  }
  EXPECT_NE(key.find("executable: "), std::string::npos);
}

TEST(PlanCache, StoresAndLoadsBitForBit) {
  const fs::path dir = freshDir("exact");
  CachedPlan plan;
  plan.zmp_offset = {{0.1, -1.0 / 3.0}, {std::nextafter(0.0, 1.0), -0.0}, {1e-300, 12345.678901234567}};
  plan.check.cop_error_max_m = std::numeric_limits<double>::infinity();
  plan.check.cop_outside_max_m = 0.1 + 0.2;
  plan.check.t_outside_max = 2.719;
  plan.check.contacts_at_max.foot = {gait::FootPhase::Toe, gait::FootPhase::None};
  plan.check.step_at_max = 7;
  plan.check.failure = "singular task inertia (Λ*) at t = 2.719 s";
  storeCachedPlan(dir.string(), "key A", plan);
  const std::optional<CachedPlan> back = loadCachedPlan(dir.string(), "key A");
  ASSERT_TRUE(back.has_value());
  ASSERT_EQ(back->zmp_offset.size(), plan.zmp_offset.size());
  for (size_t i = 0; i < plan.zmp_offset.size(); ++i) {
    for (int a = 0; a < 2; ++a) {
      EXPECT_EQ(back->zmp_offset[i][a], plan.zmp_offset[i][a]) << i;
      EXPECT_EQ(std::signbit(back->zmp_offset[i][a]), std::signbit(plan.zmp_offset[i][a])) << i;
    }
  }
  EXPECT_EQ(back->check.cop_error_max_m, plan.check.cop_error_max_m);
  EXPECT_EQ(back->check.cop_outside_max_m, plan.check.cop_outside_max_m);
  EXPECT_EQ(back->check.t_outside_max, plan.check.t_outside_max);
  EXPECT_EQ(back->check.contacts_at_max, plan.check.contacts_at_max);
  EXPECT_EQ(back->check.step_at_max, 7);
  EXPECT_EQ(back->check.failure, plan.check.failure);
  // Nothing under another key, and no temporary file left behind.
  EXPECT_FALSE(loadCachedPlan(dir.string(), "key B").has_value());
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().extension(), ".json") << entry.path();
  }
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(PlanCache, RefusesFilesItCannotTrust) {
  const fs::path dir = freshDir("refuse");
  EXPECT_FALSE(loadCachedPlan(dir.string(), "k").has_value());  // no folder
  storeCachedPlan(dir.string(), "k", CachedPlan{});
  const fs::path file = fs::directory_iterator(dir)->path();
  for (const std::string& text : {std::string("{not json"), std::string("{\"key\": \"k\"}"),
                                  std::string("{\"key\": \"other\", \"zmp_offset_m\": [], \"check\": {}}")}) {
    std::ofstream(file) << text;
    EXPECT_FALSE(loadCachedPlan(dir.string(), "k").has_value()) << text;
  }
  fs::remove_all(dir);
}

TEST(PlanCache, AWalkOnAKeptPlanWalksAsOneThatPlanned) {
  const fs::path cache = freshDir("walk"), first = freshDir("first"), reused = freshDir("reused"), planned = freshDir("planned");
  const std::string preset = std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml";
  const Config a = loadConfig(preset, {"gait.steps=6"});
  const Config b = loadConfig(preset, {"gait.steps=6", "control.foot_moment=zero", "ground.friction=0.8",
                                       "control.shoulder_kp=100", "perturb.force=5", "perturb.time=3"});
  const RunSummary s_first = runWalk(a, first.string(), false, false, cache.string());
  const RunSummary s_reused = runWalk(b, reused.string(), false, false, cache.string());
  const RunSummary s_planned = runWalk(b, planned.string(), false, false);
  EXPECT_FALSE(s_first.plan_from_cache);
  EXPECT_TRUE(s_reused.plan_from_cache);
  EXPECT_FALSE(s_planned.plan_from_cache);
  EXPECT_EQ(s_reused.status, "finished") << s_reused.reason;
  for (const char* file : {"timeseries.csv", "qpos.csv", "torques.csv", "events.csv", "config.yaml"})
    EXPECT_EQ(bytesOf(reused / file), bytesOf(planned / file)) << file;
  EXPECT_EQ(s_reused.plan_cop_error, s_planned.plan_cop_error);
  nlohmann::json j;
  std::ifstream(reused / "summary.json") >> j;
  EXPECT_EQ(j["plan"]["from_cache"], true);
  for (const fs::path& dir : {cache, first, reused, planned}) fs::remove_all(dir);
}

}  // namespace
}  // namespace armswing::experiment
