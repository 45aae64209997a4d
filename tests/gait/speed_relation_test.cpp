// The stride time from walking speed: Grieve's table on its bodies, dynamic similarity across
// heights, and the textbook step length at the preferred speed.
#include "gait/speed_relation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace armswing::gait {
namespace {

TEST(SpeedRelation, ReproducesGrievesStrideTimesOnTheTablesBodies) {
  const double speed[] = {0.8, 1.0, 1.33, 1.45, 1.6};
  const double stride[] = {1.39, 1.22, 1.04, 0.99, 0.93};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(strideTimeForSpeed(speed[i], kStrideTableHeight_m), stride[i], 1e-12);
  // Between and beyond the table: linear, so faster is always quicker.
  for (double v = 0.5; v < 2.0; v += 0.05) {
    EXPECT_GT(strideTimeForSpeed(v, 1.75), strideTimeForSpeed(v + 0.05, 1.75)) << v;
  }
}

TEST(SpeedRelation, TallerBodiesWalkAtTheSameFroudeNumber) {
  // Height × s² and speed × s give stride time × s.
  for (double s : {0.9, 1.1}) {
    for (double v : {0.8, 1.3, 1.7}) {
      EXPECT_NEAR(strideTimeForSpeed(v * s, 1.75 * s * s), s * strideTimeForSpeed(v, 1.75), 1e-12);
    }
  }
}

TEST(SpeedRelation, StepLengthAtHumanSpeedsIsAboutFourTenthsOfHeight) {
  for (double h : {1.55, 1.75, 1.95}) {
    const double step = 1.4 * strideTimeForSpeed(1.4, h) / 2.0;
    EXPECT_GT(step / h, 0.36) << h;
    EXPECT_LT(step / h, 0.45) << h;
  }
}

}  // namespace
}  // namespace armswing::gait
