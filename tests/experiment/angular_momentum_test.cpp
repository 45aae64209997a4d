// The vertical angular-momentum budget (hz_legs, hz_arms, hz_trunk, hz_total): the whole body's
// equals MuJoCo's own angular momentum of the world body's subtree (mj_subtreeVel) in perturbed
// states of the human, the groups add up to it to round-off, one spinning body has I ω, a body in
// no group is refused by name, and the steady-state tally's cancellation follows its definition.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../support/human_fixture.hpp"
#include "experiment/angular_momentum.hpp"
#include "robot/robot_view.hpp"
#include "sim/mujoco_support.hpp"

namespace armswing::experiment {
namespace {

TEST(AngularMomentum, WholeBodyIsMujocosSubtreeAngularMomentum) {
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    test::HumanFixture f(seed, 0.3, 1.5);
    mjModel* m = f.model.get();
    mjData* d = f.data.get();
    robot::RobotView view(m);
    view.update(d->qpos, d->qvel);
    AngularMomentumProbe probe(m);
    AngularMomentumZ h;
    probe.measure(view, h);

    // Independent: MuJoCo's subtree angular momentum of the world body, about the whole-body COM.
    mj_subtreeVel(m, d);
    const double h_mujoco = d->subtree_angmom[2];
    EXPECT_NEAR(h.h_z_total, h_mujoco, 1e-9 * (1.0 + std::abs(h_mujoco))) << "seed " << seed;
    EXPECT_GT(std::abs(h_mujoco), 1e-3) << "seed " << seed << ": the state moves about the vertical";
    double sum = 0.0;
    for (double g : h.h_z_group) sum += g;
    EXPECT_NEAR(sum, h.h_z_total, 1e-14 * (1.0 + h.h_z_abs_segments)) << "seed " << seed;
    EXPECT_GE(h.h_z_abs_segments + 1e-12, std::abs(h.h_z_group[kGroupLegs]) + std::abs(h.h_z_group[kGroupArms]) +
                                              std::abs(h.h_z_group[kGroupTrunk]))
        << "seed " << seed;
  }
}

TEST(AngularMomentum, EveryHumanBodyIsInItsGroup) {
  EXPECT_EQ(bodyGroupOf("thigh_l"), kGroupLegs);
  EXPECT_EQ(bodyGroupOf("shank_r"), kGroupLegs);
  EXPECT_EQ(bodyGroupOf("foot_l"), kGroupLegs);
  EXPECT_EQ(bodyGroupOf("upper_arm_r"), kGroupArms);
  EXPECT_EQ(bodyGroupOf("forearm_l"), kGroupArms);
  EXPECT_EQ(bodyGroupOf("hand_r"), kGroupArms);
  EXPECT_EQ(bodyGroupOf("pelvis"), kGroupTrunk);
  EXPECT_EQ(bodyGroupOf("torso"), kGroupTrunk);
  EXPECT_EQ(bodyGroupOf("head"), kGroupTrunk);
  EXPECT_EQ(bodyGroupOf("tail"), -1);
  test::HumanFixture f;
  EXPECT_NO_THROW(AngularMomentumProbe{f.model.get()});
}

// A model of one free body named `name` (box inertia 0.1, 0.2, 0.3 kg·m² about its axes, 2 kg).
sim::ModelPtr oneBody(const std::string& name) {
  return sim::loadModelFromString(R"(<mujoco><worldbody><body name=")" + name + R"(" pos="0 0 1">
      <freejoint/><inertial pos="0 0 0" mass="2" diaginertia="0.1 0.2 0.3"/>
      </body></worldbody></mujoco>)");
}

TEST(AngularMomentum, OneSpinningBodyCarriesIOmega) {
  sim::installMujocoHandlers();
  const sim::ModelPtr model = oneBody("torso");
  mjModel* m = model.get();
  sim::DataPtr data{mj_makeData(m)};
  mjData* d = data.get();
  d->qvel[0] = 1.0;  // moving forward: no angular momentum about its own centre of mass
  d->qvel[5] = 2.0;  // spinning about its z axis (= W z) at 2 rad/s
  mj_forward(m, d);
  robot::RobotView view(m);
  view.update(d->qpos, d->qvel);
  AngularMomentumProbe probe(m);
  AngularMomentumZ h;
  probe.measure(view, h);
  EXPECT_NEAR(h.h_z_total, 0.3 * 2.0, 1e-12);
  EXPECT_NEAR(h.h_z_group[kGroupTrunk], 0.6, 1e-12);
  EXPECT_NEAR(h.h_z_abs_segments, 0.6, 1e-12);
}

TEST(AngularMomentum, ABodyInNoGroupIsRefusedByName) {
  sim::installMujocoHandlers();
  const sim::ModelPtr model = oneBody("tail");
  try {
    AngularMomentumProbe probe(model.get());
    FAIL() << "a body in no group was accepted";
  } catch (const sim::MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("'tail'"), std::string::npos) << e.what();
  }
}

TEST(AngularMomentum, TallyCancellationIsOneMinusTheRmsRatio) {
  AngularMomentumTally tally;
  EXPECT_TRUE(std::isnan(tally.result().cancellation));
  // Legs +1 and arms −0.8 (trunk 0) in every sample, the segments carrying 1.2 + 1.0 in all.
  for (int i = 0; i < 10; ++i) {
    AngularMomentumZ h;
    const double s = i % 2 ? 1.0 : -1.0;
    h.h_z_group = {s * 1.0, -s * 0.8, 0.0};
    h.h_z_total = s * 0.2;
    h.h_z_abs_segments = 2.2;
    tally.add(h);
  }
  const AngularMomentumBudget b = tally.result();
  EXPECT_EQ(b.samples, 10);
  EXPECT_NEAR(b.rms_total, 0.2, 1e-12);
  EXPECT_NEAR(b.rms_group[kGroupLegs], 1.0, 1e-12);
  EXPECT_NEAR(b.rms_abs_groups, 1.8, 1e-12);
  EXPECT_NEAR(b.cancellation, 1.0 - 0.2 / 2.2, 1e-12);
  EXPECT_NEAR(b.cancellation_groups, 1.0 - 0.2 / 1.8, 1e-12);
}

}  // namespace
}  // namespace armswing::experiment
