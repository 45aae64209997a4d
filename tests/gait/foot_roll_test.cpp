// Rolling feet (GaitParams::foot_roll): each stance goes heel → flat → toe, the sole is toe-up at
// heel strike and toe-down at toe-off, its pitch and the swing sole are smooth, the reference ZMP
// stays on the feet that are down, and the hip-height plan never asks a leg for more reach and rises
// slowly out of the start.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "gait/gait_plan.hpp"
#include "gait/support_polygon.hpp"

namespace armswing::gait {
namespace {

// A human-like rolling walk: 0.65 m steps every 0.5 s, 20 % double support.
GaitParams rollingWalk() {
  GaitParams p;
  p.steps = 8;
  p.step_length = 0.65;
  p.step_width = 0.1;
  p.half_period = 0.5;
  p.double_support_ratio = 0.2;
  p.p_W_soleL0 = {0.0, 0.05, 0.0};
  p.p_W_soleR0 = {0.0, -0.05, 0.0};
  p.com_height = 0.9;
  p.foot_roll = true;
  p.foot_length = 0.26;
  p.heel_strike_pitch = 15.0 * M_PI / 180.0;
  p.toe_off_pitch = 30.0 * M_PI / 180.0;
  return p;
}

// Plan evaluated at t.
GaitSample at(const GaitPlan& plan, double t) {
  GaitSample s;
  plan.sample(t, s);
  return s;
}

TEST(FootRoll, EveryStanceGoesHeelFlatToeWithTheSolePitchedAtContactAndToeOff) {
  const GaitParams p = rollingWalk();
  const GaitPlan plan(p);
  const std::vector<Footstep>& steps = plan.footsteps();
  // Stances that start with a heel strike and end with a toe-off: landed by steps 1 … steps−2.
  for (int k = 1; k + 2 <= p.steps; ++k) {
    const Footstep& land = steps[static_cast<std::size_t>(k - 1)];
    const Footstep& lift = steps[static_cast<std::size_t>(k + 1)];
    ASSERT_EQ(land.left, lift.left);
    const int foot = land.left ? 0 : 1;
    std::vector<FootPhase> sequence;
    for (double t = land.t_touchdown + 1e-4; t < lift.t_liftoff; t += 1e-3) {
      const FootPhase ph = at(plan, t).contacts.foot[foot];
      if (sequence.empty() || sequence.back() != ph) sequence.push_back(ph);
    }
    EXPECT_EQ(sequence, (std::vector<FootPhase>{FootPhase::Heel, FootPhase::Flat, FootPhase::Toe})) << "step " << k;
    EXPECT_NEAR(at(plan, land.t_touchdown + 1e-6).pitch[foot], p.heel_strike_pitch, 1e-6);
    // The closing step leaves at half the toe-off pitch (foot_roll.cpp, kClosingToeOffShare).
    const double toe_off = k + 2 == p.steps ? 0.5 * p.toe_off_pitch : p.toe_off_pitch;
    EXPECT_NEAR(at(plan, lift.t_liftoff - 1e-6).pitch[foot], -toe_off, 1e-5) << "step " << k;  // still turning
    EXPECT_EQ(at(plan, lift.t_liftoff + 1e-3).contacts.foot[foot], FootPhase::None);
  }
}

TEST(FootRoll, PitchAndSwingSoleAreSmoothAndTheirRatesConsistent) {
  const GaitPlan plan(rollingWalk());
  const double dt = 1e-5;
  for (double t = 1.9; t < plan.duration() - 1.0; t += 0.0137) {
    const GaitSample a = at(plan, t - dt), b = at(plan, t + dt), s = at(plan, t);
    for (int foot = 0; foot < 2; ++foot) {
      EXPECT_NEAR((b.pitch[foot] - a.pitch[foot]) / (2 * dt), s.pitch_rate[foot], 1e-3) << "t " << t;
      EXPECT_NEAR((b.pitch_rate[foot] - a.pitch_rate[foot]) / (2 * dt), s.pitch_acc[foot], 0.2) << "t " << t;
    }
    // Each sole's centre moves continuously (no jump where a phase changes).
    EXPECT_LT((b.p_W_soleL - a.p_W_soleL).norm(), 1e-3) << "t " << t;
    EXPECT_LT((b.p_W_soleR - a.p_W_soleR).norm(), 1e-3) << "t " << t;
  }
}

// A sole that pushed off leaves its toe still turning: across liftoff its pitch rate and its
// centre's velocity carry on (the centre turning about the toe edge), the pitch keeps turning
// toe-down a little after liftoff, and the toe edge does not sink below the floor. A swing that
// left from rest made the swing leg's thigh reverse at liftoff (docs/human_gait.md).
TEST(FootRoll, SoleLeavesTheToeStillTurningAndKeepsItsVelocity) {
  const GaitParams p = rollingWalk();
  const GaitPlan plan(p);
  const double eps = 1e-6;
  for (int k = 2; k < p.steps; ++k) {
    const Footstep& step = plan.footsteps()[static_cast<std::size_t>(k - 1)];
    const int foot = step.left ? 0 : 1;
    const double t = step.t_liftoff;
    const GaitSample before = at(plan, t - eps), after = at(plan, t + eps);
    ASSERT_EQ(before.contacts.foot[foot], FootPhase::Toe) << "step " << k;
    ASSERT_EQ(after.contacts.foot[foot], FootPhase::None) << "step " << k;
    EXPECT_LT(before.pitch_rate[foot], -1.0) << "step " << k;  // still turning toe-down, rad/s
    EXPECT_NEAR(after.pitch_rate[foot], before.pitch_rate[foot], 1e-3) << "step " << k;
    // The centre's velocity just before liftoff, by differences of the pivoting sole.
    const Eigen::Vector3d& (*sole)(const GaitSample&, int) = [](const GaitSample& s, int f) -> const Eigen::Vector3d& {
      return f == 0 ? s.p_W_soleL : s.p_W_soleR;
    };
    const double h = 1e-4;
    const Eigen::Vector3d v_before = (sole(at(plan, t - eps), foot) - sole(at(plan, t - h), foot)) / (h - eps);
    EXPECT_GT(v_before.x(), 0.2) << "step " << k;
    EXPECT_GT(v_before.z(), 0.2) << "step " << k;
    EXPECT_LT((after.v_W_swing - v_before).norm(), 0.01) << "step " << k;
    EXPECT_LT(at(plan, t + 0.05).pitch[foot], -p.toe_off_pitch) << "step " << k;
    // The toe edge (half a sole ahead of the centre along the pitched sole) stays on or above the floor.
    for (double dt = 0.0; dt < 0.1; dt += 0.002) {
      const GaitSample s = at(plan, t + dt);
      const double toe_z = sole(s, foot).z() - 0.5 * p.foot_length * std::sin(-s.pitch[foot]);
      EXPECT_GT(toe_z, -1e-4) << "step " << k << " dt " << dt;
    }
  }
}

TEST(FootRoll, ReferenceZmpStaysOnTheFeetThatAreDown) {
  const GaitParams p = rollingWalk();
  const GaitPlan plan(p);
  for (double t = 0.0; t <= plan.duration(); t += 0.002) {
    const GaitSample s = at(plan, t);
    std::vector<Eigen::Vector2d> corners;
    for (int foot = 0; foot < 2; ++foot) {
      const FootPhase ph = s.contacts.foot[foot];
      if (ph == FootPhase::None) continue;
      // The sole's footprint as if flat at its placement: front two corners first.
      const double half = 0.5 * p.foot_length;
      const Eigen::Vector2d centre =
          ph == FootPhase::Flat ? Eigen::Vector2d((foot == 0 ? s.p_W_soleL : s.p_W_soleR).head<2>())
                                : Eigen::Vector2d(s.p_W_load[foot] + Eigen::Vector2d(ph == FootPhase::Heel ? half : -half, 0));
      const std::vector<Eigen::Vector2d> c = soleCorners(centre, Eigen::Vector2d::UnitX(), p.foot_length, 0.09);
      const auto first = c.begin() + (ph == FootPhase::Heel ? 2 : 0);
      corners.insert(corners.end(), first, first + (ph == FootPhase::Flat ? 4 : 2));
    }
    EXPECT_LT(distanceOutsideHull(s.p_W_zmp, corners), 1e-9) << "t " << t;
  }
}

TEST(FootRoll, HipHeightNeverAsksAGroundedLegForMoreThanItsReach) {
  GaitParams p = rollingWalk();
  p.hip_from_legs = true;
  p.legs.z_W_pelvis_stand = 0.93;
  const GaitPlan plan(p);
  const LegGeometry& g = p.legs;
  const double straight = g.thigh_m + g.shank_m;
  const double dt = 1e-4;
  for (double t = 0.0; t < plan.duration(); t += 0.01) {
    const GaitSample s = at(plan, t);
    EXPECT_LE(s.z_W_hip, g.z_W_pelvis_stand + 1e-12);
    EXPECT_NEAR((at(plan, t + dt).z_W_hip - at(plan, t - dt).z_W_hip) / (2 * dt), s.vz_W_hip, 0.03) << "t " << t;
    for (int foot = 0; foot < 2; ++foot) {
      if (s.contacts.foot[foot] == FootPhase::None) continue;
      const Eigen::Vector3d& sole = foot == 0 ? s.p_W_soleL : s.p_W_soleR;
      const Eigen::Vector3d ankle = sole + Eigen::AngleAxisd(-s.pitch[foot], Eigen::Vector3d::UnitY()) * g.p_sole_to_ankle;
      const Eigen::Vector3d hip(s.p_W_com.x() + g.p_com_to_pelvis.x(),
                                s.p_W_com.y() + g.p_com_to_pelvis.y() + (foot == 0 ? 1 : -1) * g.hip_half_width_m,
                                s.z_W_hip);
      EXPECT_LT((hip - ankle).norm(), straight) << "t " << t << " foot " << foot;
    }
  }
}

// Out of the start the hip height rises slowly (the first step's dip is the walk's lowest): over the
// first four half periods after standing its planned rate stays near 0.1 m/s, and later the gait's
// own rise, up to 0.25 m/s, is allowed (0.26 m/s in the start too without the limit).
TEST(FootRoll, HipHeightRisesSlowlyOutOfTheStart) {
  GaitParams p = rollingWalk();
  p.hip_from_legs = true;
  p.legs.z_W_pelvis_stand = 0.93;
  const GaitPlan plan(p);
  // The smoothing reaches 0.12 s: the start's window ends that much before the limit does.
  const double t_end = p.stand_time + 4.0 * p.half_period, reach = 0.12;
  double rise_start = 0.0, rise_later = 0.0;
  for (double t = 0.0; t < plan.duration(); t += 0.005) {
    const double v = at(plan, t).vz_W_hip;
    if (t < t_end - reach) rise_start = std::max(rise_start, v);
    if (t > t_end + reach) rise_later = std::max(rise_later, v);
  }
  EXPECT_LE(rise_start, 0.12);  // the double-support dips' lowering adds a little to the 0.1
  EXPECT_GT(rise_later, 0.2);
}

TEST(FootRoll, FlatFeetHaveNoPitchAndLoadAtTheSoleCentres) {
  GaitParams p = rollingWalk();
  p.foot_roll = false;
  const GaitPlan plan(p);
  for (double t = 0.0; t < plan.duration(); t += 0.05) {
    const GaitSample s = at(plan, t);
    for (int foot = 0; foot < 2; ++foot) {
      EXPECT_EQ(s.pitch[foot], 0.0);
      EXPECT_NE(s.contacts.foot[foot], FootPhase::Heel);
      EXPECT_NE(s.contacts.foot[foot], FootPhase::Toe);
    }
    EXPECT_EQ(s.p_W_load[0], s.p_W_soleL.head<2>());
    EXPECT_EQ(s.p_W_load[1], s.p_W_soleR.head<2>());
  }
}

}  // namespace
}  // namespace armswing::gait
