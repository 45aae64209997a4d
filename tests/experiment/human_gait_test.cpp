// The human preset's walk (configs/human.yaml, 1.0 m/s): 20 steps at the asked speed, every
// steady stance heel → flat → toe with the sole toe-up at contact and toe-down at toe-off, a
// stance knee within 25° of straight at mid single support, a swing knee that flexes like a
// person's, and a vertical angular momentum whose rate the measured ground forces account for.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/config.hpp"
#include "experiment/run_walk.hpp"
#include "gait/speed_relation.hpp"

namespace armswing::experiment {
namespace {

namespace fs = std::filesystem;

// timeseries.csv as columns of text, by header name.
std::map<std::string, std::vector<std::string>> readColumns(const fs::path& csv_path) {
  std::ifstream csv(csv_path);
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<std::string>> columns;
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::string cell;
    for (size_t i = 0; i < names.size() && std::getline(row, cell, ','); ++i) columns[names[i]].push_back(cell);
  }
  return columns;
}

TEST(HumanGait, WalksTwentyStepsHeelToToeAtTheAskedSpeed) {
  const Config config = loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/human.yaml", {});
  const fs::path out = fs::temp_directory_path() / ("armswing_human_" + std::to_string(::getpid()));
  const RunSummary s = runWalk(config, out.string(), false);
  ASSERT_EQ(s.status, "finished") << s.reason;
  EXPECT_EQ(s.steps_completed, 20);
  EXPECT_NEAR(s.distance, s.planned_distance, 0.01 * s.planned_distance);

  // summary.json's gait cycle says the same as the timeseries below.
  const GaitCycleMetrics& g = s.gait_cycle;
  EXPECT_GE(g.stances, 12);
  EXPECT_EQ(g.heel_flat_toe, g.stances);
  EXPECT_GE(g.sole_pitch_at_contact_deg.min, 10.0);
  EXPECT_LE(g.sole_pitch_at_toe_off_deg.max, -20.0);
  EXPECT_LE(g.stance_knee_mid_single_support_deg.max, 25.0);
  EXPECT_GE(g.swings, 12);
  EXPECT_GE(g.swing_knee_peak_deg.min, 45.0);
  // The yaw budget: each physics step's measured contact forces turn the body by what its vertical
  // angular momentum about the COM gains over that step: the feet's free moments and their
  // horizontal forces' lever add up to dH_z/dt within 2 % of its RMS, in single and double support.
  for (const YawBudget& b : s.arm_swing.yaw_budget) {
    EXPECT_GT(b.ticks, 1000);
    EXPECT_GT(b.rms_rate_Nm, 1.0);
    EXPECT_LT(b.rms_residual_Nm, 0.02 * b.rms_rate_Nm);
    EXPECT_NEAR(b.free_share + b.lever_share, 1.0, 0.02);
  }

  auto c = readColumns(out / "timeseries.csv");
  const size_t n = c["time"].size();
  ASSERT_GT(n, 1000u);
  const auto num = [&](const char* col, size_t i) { return std::stod(c[col][i]); };
  // Steady state: steps 3 to 17.
  size_t first = n, last = 0;
  for (size_t i = 0; i < n; ++i) {
    const int step = std::stoi(c["step"][i]);
    if (step >= 3 && step <= 17) first = std::min(first, i), last = i;
  }
  const double speed = (num("com_x", last) - num("com_x", first)) / (num("time", last) - num("time", first));
  EXPECT_NEAR(speed, config.gait.speed, 0.05 * config.gait.speed);
  // The summary's steady-state speed and cadence (steps 3 to 18): the same speed, and two steps per
  // stride of the speed relation's stride time.
  EXPECT_NEAR(s.arm_swing.speed, speed, 0.02 * speed);
  const double stride_time = gait::strideTimeForSpeed(config.gait.speed, config.body.height_m);
  EXPECT_NEAR(s.arm_swing.cadence, 120.0 / stride_time, 0.02 * 120.0 / stride_time);
  for (const char* side : {"l", "r"}) {
    SCOPED_TRACE(side);
    const std::vector<std::string>& contact = c[std::string("contact_") + side];
    const std::string pitch = std::string("foot_") + side + "_pitch", knee = std::string("knee_flex_") + side;
    int stances = 0;
    for (size_t i = first; i <= last;) {
      if (contact[i] == "none") {
        // A swing: its knee flexes to 45° or more.
        size_t j = i;
        double knee_peak = 0.0;
        for (; j <= last && contact[j] == "none"; ++j) knee_peak = std::max(knee_peak, num(knee.c_str(), j));
        if (i > first && j <= last) {
          EXPECT_GE(knee_peak, 45.0) << "swing at t = " << c["time"][i];
        }
        i = j;
        continue;
      }
      size_t j = i;
      std::vector<std::string> phases;
      for (; j <= last && contact[j] != "none"; ++j)
        if (phases.empty() || phases.back() != contact[j]) phases.push_back(contact[j]);
      if (i > first && j <= last) {
        ++stances;
        EXPECT_EQ(phases, (std::vector<std::string>{"heel", "flat", "toe"})) << "stance at t = " << c["time"][i];
        EXPECT_GE(num(pitch.c_str(), i), 10.0) << "initial contact at t = " << c["time"][i];
        EXPECT_LE(num(pitch.c_str(), j - 1), -20.0) << "toe-off at t = " << c["time"][j - 1];
        // Near-straight in mid-stance: the knee at the middle of this foot's single support.
        std::vector<size_t> single;
        for (size_t k = i; k < j; ++k)
          if (c["support"][k] == (side[0] == 'l' ? "left" : "right")) single.push_back(k);
        ASSERT_FALSE(single.empty());
        EXPECT_LE(num(knee.c_str(), single[single.size() / 2]), 25.0) << "mid-stance at t = " << c["time"][single[single.size() / 2]];
      }
      i = j;
    }
    EXPECT_GE(stances, 6);
  }
  // events.csv: per foot, heel strikes and toe-offs alternate, and each heel strike is within
  // 30 ms of the planned contact's start (contact none → heel).
  auto e = readColumns(out / "events.csv");
  ASSERT_GE(e["time"].size(), 36u);
  for (const char* side : {"left", "right"}) {
    SCOPED_TRACE(side);
    const std::vector<std::string>& contact = c[std::string("contact_") + side[0]];
    std::string last;
    int strikes = 0;
    for (size_t k = 0; k < e["time"].size(); ++k) {
      if (e["foot"][k] != side) continue;
      EXPECT_NE(e["event"][k], last) << "two " << last << " in a row at t = " << e["time"][k];
      last = e["event"][k];
      if (last != "heel_strike") continue;
      ++strikes;
      double nearest = 1e9;
      for (size_t i = 1; i < n; ++i)
        if (contact[i - 1] == "none" && contact[i] != "none")
          nearest = std::min(nearest, std::abs(num("time", i) - std::stod(e["time"][k])));
      EXPECT_LE(nearest, 0.03) << "heel strike at t = " << e["time"][k];
    }
    EXPECT_GE(strikes, 9);
  }
  // com_vx/vy are the COM's velocity (central differences of com_x/y agree to 1 cm/s); the
  // hands hang beside the COM, the left one on the left.
  for (size_t i = first + 1; i < last; i += 7) {
    const double dt = num("time", i + 1) - num("time", i - 1);
    EXPECT_NEAR(num("com_vx", i), (num("com_x", i + 1) - num("com_x", i - 1)) / dt, 0.01) << "t = " << c["time"][i];
    EXPECT_NEAR(num("com_vy", i), (num("com_y", i + 1) - num("com_y", i - 1)) / dt, 0.01) << "t = " << c["time"][i];
    EXPECT_GT(num("hand_l_y", i), num("com_y", i) + 0.1);
    EXPECT_LT(num("hand_r_y", i), num("com_y", i) - 0.1);
    EXPECT_NEAR(num("hand_l_x", i), num("com_x", i), 0.5);
    EXPECT_LT(num("hand_r_z", i), num("com_z", i));
  }
  // torques.csv: one row per timeseries row, time and the 26 actuators.
  auto tq = readColumns(out / "torques.csv");
  EXPECT_EQ(tq.size(), 27u);
  EXPECT_EQ(tq["time"], c["time"]);
  fs::remove_all(out);
}

}  // namespace
}  // namespace armswing::experiment
