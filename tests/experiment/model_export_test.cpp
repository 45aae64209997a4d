// `armswing model --keyframes RUN --at T…`: the run's body with its poses as MJCF keyframes that
// MuJoCo loads (the nearest qpos.csv sample to each time), and the errors for a time outside the
// run, a --set beside --keyframes, and a non-body key.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "experiment/config.hpp"
#include "experiment/model_export.hpp"
#include "sim/mujoco_support.hpp"

namespace armswing::experiment {
namespace {

namespace fs = std::filesystem;

// A run directory with a default female body's config and three qpos samples, 0.01 s apart.
fs::path fakeRun() {
  const fs::path dir = fs::temp_directory_path() / ("armswing_keyframes_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Config config;
  config.body.sex = model::Sex::Female;
  std::ofstream(dir / "config.yaml") << toYaml(config);
  std::ofstream q(dir / "qpos.csv");
  q << "time,root_x\n";  // the header is not read beyond its line
  for (int i = 0; i < 3; ++i) {
    q << 0.01 * i << "," << 0.1 * i << ",0,0.9,1,0,0,0";
    for (int j = 0; j < 26; ++j) q << "," << (j == 3 ? 0.2 + i : 0.0);
    q << "\n";
  }
  return dir;
}

TEST(ModelExport, KeyframesHoldTheNearestSamplesAndLoadInMujoco) {
  const fs::path run = fakeRun();
  const ModelExport e = exportModel({}, run.string(), {0.0, 0.012});
  const sim::ModelPtr m = sim::loadModelFromString(e.mjcf);
  ASSERT_EQ(m->nkey, 2);
  EXPECT_DOUBLE_EQ(m->key_time[1], 0.01);
  EXPECT_DOUBLE_EQ(m->key_qpos[m->nq + 0], 0.1);       // root x of sample 1
  EXPECT_DOUBLE_EQ(m->key_qpos[m->nq + 7 + 3], 1.2);   // the fourth hinge of sample 1
  EXPECT_NE(e.description.find("female"), std::string::npos) << e.description;
  EXPECT_NE(e.description.find("2 keyframes"), std::string::npos) << e.description;
  fs::remove_all(run);
}

TEST(ModelExport, RefusesWhatItCannotDo) {
  const fs::path run = fakeRun();
  EXPECT_THROW(exportModel({}, run.string(), {5.0}), std::invalid_argument);        // outside the run
  EXPECT_THROW(exportModel({}, run.string(), {}), std::invalid_argument);           // no --at
  EXPECT_THROW(exportModel({"body.mass=80"}, run.string(), {0.0}), std::invalid_argument);
  EXPECT_THROW(exportModel({}, "", {0.0}), std::invalid_argument);                  // --at alone
  EXPECT_THROW(exportModel({"gait.steps=3"}, "", {}), ConfigError);
  EXPECT_THROW(exportModel({}, (run / "nothing").string(), {0.0}), std::invalid_argument);
  fs::remove_all(run);
}

}  // namespace
}  // namespace armswing::experiment
