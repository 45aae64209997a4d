// Gait events from the measured vertical force: a clean landing and lift-off give one heel strike
// and one toe-off at the first tick past the threshold; a bouncing landing is still one strike;
// events.csv lists them in time order.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "experiment/gait_events.hpp"

namespace armswing::experiment {
namespace {

TEST(GaitEvents, OneStrikeAndOneToeOffPerStanceEvenWhenTheLandingBounces) {
  GaitEventDetector d(20.0);
  const double dt = 0.001;
  // Left foot: stands, lifts at t = 0.1, lands at 0.5 with a 5 ms bounce at 0.503, stands on.
  for (int i = 0; i < 1000; ++i) {
    const double t = i * dt;
    const bool bounce = t >= 0.503 && t < 0.508;
    const double left = (t < 0.1 || (t >= 0.5 && !bounce)) ? 400.0 : 0.0;
    d.add(t, t < 0.5 ? 1 : 2, {left, 400.0});
  }
  ASSERT_EQ(d.events().size(), 2u);
  EXPECT_NEAR(d.events()[0].time, 0.1, 1e-9);
  EXPECT_FALSE(d.events()[0].strike);
  EXPECT_EQ(d.events()[0].foot, 0);
  EXPECT_EQ(d.events()[0].step, 1);
  EXPECT_NEAR(d.events()[1].time, 0.5, 1e-9);
  EXPECT_TRUE(d.events()[1].strike);
  EXPECT_EQ(d.events()[1].step, 2);
}

TEST(GaitEvents, ACrossingShorterThanTheHoldIsNoEvent) {
  GaitEventDetector d(20.0);
  for (int i = 0; i < 100; ++i) d.add(i * 0.001, 0, {i >= 40 && i < 55 ? 0.0 : 300.0, 300.0});
  EXPECT_TRUE(d.events().empty());
}

TEST(GaitEvents, EventsCsvListsThemInTimeOrder) {
  const std::string path = (std::filesystem::temp_directory_path() / ("armswing_events_" + std::to_string(::getpid()))).string();
  ASSERT_TRUE(writeGaitEvents(path, {{0.5, 1, true, 2}, {0.25, 0, false, 1}}));
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(ss.str(), "time,foot,event,step\n0.250,left,toe_off,1\n0.500,right,heel_strike,2\n");
  std::filesystem::remove(path);
  EXPECT_FALSE(writeGaitEvents("/nonexistent-dir/events.csv", {}));
}

}  // namespace
}  // namespace armswing::experiment
