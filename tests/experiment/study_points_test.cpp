// The points of `armswing study`: grids multiply in the order given, samples come out the same for
// a seed (and differ for another), and bad grids or samples are refused naming what is allowed.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/config.hpp"
#include "experiment/study.hpp"
#include "experiment/study_points.hpp"

namespace {

using armswing::experiment::ConfigError;
using armswing::experiment::GridAxis;
using armswing::experiment::parseGridAxis;
using armswing::experiment::parseSampleAxis;
using armswing::experiment::SampleAxis;
using armswing::experiment::studyPoints;

// The message of the ConfigError that `f` throws ("" when it throws none).
template <class F>
std::string configError(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(StudyPoints, GridsMultiplyFirstSlowestWithSortingIds) {
  const auto points = studyPoints({parseGridAxis("gait.step_length=0.25,0.3", "--grid"),
                                   parseGridAxis("body.height=1.65,1.85", "--grid")},
                                  {}, 0, 1);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].id, "0000_gait.step_length=0.25_body.height=1.65");
  EXPECT_EQ(points[1].id, "0001_gait.step_length=0.25_body.height=1.85");
  EXPECT_EQ(points[2].id, "0002_gait.step_length=0.3_body.height=1.65");
  EXPECT_EQ(points[3].id, "0003_gait.step_length=0.3_body.height=1.85");
  EXPECT_EQ(points[3].values[0], (std::pair<std::string, std::string>{"gait.step_length", "0.3"}));
  EXPECT_EQ(points[3].values[1], (std::pair<std::string, std::string>{"body.height", "1.85"}));
}

TEST(StudyPoints, SamplesAreTheSameForASeedAndCrossTheGrid) {
  const std::vector<SampleAxis> axes = {parseSampleAxis("body.height=normal:1.75:0.07"),
                                        parseSampleAxis("body.mass=uniform:60:90")};
  const auto a = armswing::experiment::drawSamples(axes, 3, 7), b = armswing::experiment::drawSamples(axes, 3, 7);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, armswing::experiment::drawSamples(axes, 3, 8));
  for (const auto& row : a) {
    const double h = std::stod(row[0]), m = std::stod(row[1]);
    EXPECT_NEAR(h, 1.75, 5 * 0.07);
    EXPECT_GE(m, 60.0);
    EXPECT_LT(m, 90.0);
  }
  // Each grid point with every sample, samples fastest; the same draws under every grid value.
  const auto points = studyPoints({parseGridAxis("gait.step_length=0.25,0.3", "--grid")}, axes, 3, 7);
  ASSERT_EQ(points.size(), 6u);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(points[j].values[0].second, "0.25");
    EXPECT_EQ(points[3 + j].values[0].second, "0.3");
    EXPECT_EQ(points[j].values[1].second, a[j][0]);
    EXPECT_EQ(points[3 + j].values[2].second, a[j][1]);
  }
}

TEST(StudyPoints, TheNormalDrawsHaveTheAskedMeanAndSpread) {
  const auto rows = armswing::experiment::drawSamples({parseSampleAxis("x=normal:2:0.5")}, 4000, 11);
  double sum = 0.0, sq = 0.0;
  for (const auto& r : rows) sum += std::stod(r[0]), sq += std::stod(r[0]) * std::stod(r[0]);
  const double mean = sum / rows.size(), sd = std::sqrt(sq / rows.size() - mean * mean);
  EXPECT_NEAR(mean, 2.0, 4 * 0.5 / std::sqrt(4000.0));
  EXPECT_NEAR(sd, 0.5, 0.03);
}

TEST(StudyPoints, BadGridsAndSamplesNameWhatIsAllowed) {
  EXPECT_NE(configError([] { parseGridAxis("gait.steps", "--grid"); }).find("allowed: key=v1,v2"), std::string::npos);
  EXPECT_NE(configError([] { parseGridAxis("gait.steps=4,,6", "--grid"); }).find("empty value"), std::string::npos);
  EXPECT_NE(configError([] { parseSampleAxis("body.height=normal:1.7:0"); }).find("SD <= 0"), std::string::npos);
  EXPECT_NE(configError([] { parseSampleAxis("body.height=uniform:2:1"); }).find("LO >= HI"), std::string::npos);
  EXPECT_NE(configError([] { parseSampleAxis("body.height=gauss:1:2"); }).find("not a distribution"), std::string::npos);
  EXPECT_NE(configError([] { parseSampleAxis("body.height=normal:x:2"); }).find("not a finite number"), std::string::npos);
  EXPECT_NE(configError([] {
              studyPoints({parseGridAxis("gait.steps=4", "--grid"), parseGridAxis("gait.steps=6", "--grid")}, {}, 0, 1);
            }).find("varied twice"),
            std::string::npos);
  EXPECT_NE(configError([] { studyPoints({}, {}, 0, 1); }).find("nothing varies"), std::string::npos);
  EXPECT_NE(configError([] { studyPoints({}, {parseSampleAxis("body.height=normal:1.7:0.1")}, 0, 1); }).find("--samples"),
            std::string::npos);
}

TEST(StudyPoints, ABadPointIsNamedWithItsKeyAndValue) {
  armswing::experiment::StudyRequest r;
  r.grids = {parseGridAxis("gait.steps=4,-3", "--grid")};
  const std::string msg = configError([&] { armswing::experiment::prepareStudy(r); });
  EXPECT_NE(msg.find("gait.steps"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'-3'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("point 0001_gait.steps=-3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("allowed"), std::string::npos) << msg;
}

}  // namespace
