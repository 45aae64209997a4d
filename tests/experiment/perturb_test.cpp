// Pushes (perturb.*): a table of which pushes the dynamic walk survives with the stance foot's
// vertical moment free and zero, printed to the test log; the push shows in the log columns
// push_x / push_y over its interval, a small push is survived and a large one is not.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiment/config.hpp"
#include "experiment/run_walk.hpp"

namespace armswing::experiment {
namespace {

namespace fs = std::filesystem;

// One push of 0.1 s on the torso during the third step's single support (t = 4.1 s).
struct Push {
  // perturb.direction.
  const char* direction;
  // perturb.force, N.
  double force_N;
};

// Runs the dynamic preset (8 steps) with `push` and foot moment `mode`; returns the summary and
// leaves the run directory at `out`.
RunSummary walkWithPush(const Push& push, const char* mode, const fs::path& out) {
  char force[32];
  std::snprintf(force, sizeof force, "%g", push.force_N);
  const Config config = loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml",
                                   {"gait.steps=8", std::string("control.foot_moment=") + mode,
                                    std::string("perturb.force=") + force,
                                    std::string("perturb.direction=") + push.direction, "perturb.time=4.1",
                                    "perturb.duration=0.1", "perturb.body=torso"});
  return runWalk(config, out.string(), false);
}

TEST(Perturb, SurvivalTableFreeAndZero) {
  const Push pushes[] = {{"left", 20}, {"left", 40}, {"forward", 60}, {"forward", 80}, {"left", 300}};
  const fs::path dir = fs::temp_directory_path() / ("armswing_push_" + std::to_string(::getpid()));
  std::ostringstream table;
  table << "push (0.1 s on the torso at t = 4.1 s) | free | zero\n";
  bool survived[5][2];
  for (int i = 0; i < 5; ++i) {
    table << pushes[i].direction << ' ' << pushes[i].force_N << " N |";
    for (int c = 0; c < 2; ++c) {
      const char* mode = c == 0 ? "free" : "zero";
      const RunSummary s = walkWithPush(pushes[i], mode, dir / (std::to_string(i) + mode));
      survived[i][c] = s.status == "finished";
      table << ' ' << (survived[i][c] ? "walks" : s.status + " (" + s.reason + ")") << " |";
    }
    table << '\n';
  }
  std::printf("%s", table.str().c_str());

  // 2 N·s sideways is survived in both conditions; 30 N·s topples both.
  EXPECT_TRUE(survived[0][0] && survived[0][1]) << table.str();
  EXPECT_FALSE(survived[4][0] || survived[4][1]) << table.str();

  // The push is in the log: push_y = 20 N from 4.1 s for 0.1 s (rows every 10 ms), else 0.
  std::ifstream csv(dir / "0free" / "timeseries.csv");
  std::string line;
  std::getline(csv, line);
  ASSERT_NE(line.find(",push_x,push_y"), std::string::npos);
  // push_y's field index, by name (columns after it may be added).
  const auto field = [](const std::string& text, long index) {
    size_t at = 0;
    for (long i = 0; i < index; ++i) at = text.find(',', at) + 1;
    return text.substr(at, text.find(',', at) - at);
  };
  const long push_y_index = std::count(line.begin(), line.begin() + line.find(",push_y,") + 1, ',');
  ASSERT_EQ(field(line, push_y_index), "push_y");
  int pushed_rows = 0;
  while (std::getline(csv, line)) {
    const double t = std::stod(line);
    const double push_y = std::stod(field(line, push_y_index));
    if (t >= 4.1 + 1e-9 && t < 4.2 - 1e-9) {
      EXPECT_DOUBLE_EQ(push_y, 20.0) << "t = " << t;
      ++pushed_rows;
    } else if (t < 4.1 - 1e-9 || t > 4.2 + 1e-9) {
      EXPECT_DOUBLE_EQ(push_y, 0.0) << "t = " << t;
    }
  }
  EXPECT_GE(pushed_rows, 8);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace armswing::experiment
