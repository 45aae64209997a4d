// The split step: World::beginStep then World::finishStep (mj_step1, torques, mj_step2) leaves the
// same state as World::step (mj_step), bit for bit, over a stretch of standing with contacts.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "../support/human_fixture.hpp"
#include "sim/world.hpp"

namespace armswing {
namespace {

// A world on the default human, put in the fixture's perturbed standing state.
std::unique_ptr<sim::World> standingWorld(const test::HumanFixture& f) {
  auto world = std::make_unique<sim::World>(sim::loadModelFromString(f.human.mjcf), sim::WorldOptions{});
  mjData* d = world->data();
  mju_copy(d->qpos, f.data->qpos, world->model()->nq);
  mju_copy(d->qvel, f.data->qvel, world->model()->nv);
  mj_forward(world->model(), d);
  return world;
}

// True when `count` doubles at a and b are the same bits.
bool sameBits(const mjtNum* a, const mjtNum* b, int count) { return std::memcmp(a, b, sizeof(mjtNum) * count) == 0; }

TEST(SplitStep, EqualsMjStepBitForBit) {
  test::HumanFixture f(3, 0.02, 0.1);
  auto whole = standingWorld(f), split = standingWorld(f);
  const mjModel* m = whole->model();
  ASSERT_EQ(m->opt.integrator, mjINT_EULER);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  Eigen::VectorXd tau(m->nu);
  std::string error;
  int contacts_seen = 0;
  for (int i = 0; i < 300; ++i) {
    for (int j = 0; j < m->nu; ++j) tau[j] = u(rng);
    ASSERT_TRUE(whole->step(tau, error)) << error;
    ASSERT_TRUE(split->beginStep(error)) << error;
    ASSERT_TRUE(split->finishStep(tau, error)) << error;
    const mjData* a = whole->data();
    const mjData* b = split->data();
    contacts_seen += b->ncon;
    ASSERT_EQ(a->time, b->time);
    ASSERT_TRUE(sameBits(a->qpos, b->qpos, m->nq)) << "qpos differs after step " << i;
    ASSERT_TRUE(sameBits(a->qvel, b->qvel, m->nv)) << "qvel differs after step " << i;
    ASSERT_TRUE(sameBits(a->qacc, b->qacc, m->nv)) << "qacc differs after step " << i;
    ASSERT_TRUE(sameBits(a->qacc_warmstart, b->qacc_warmstart, m->nv)) << "warmstart differs after step " << i;
    ASSERT_EQ(a->nefc, b->nefc);
    ASSERT_TRUE(sameBits(a->efc_force, b->efc_force, a->nefc)) << "contact forces differ after step " << i;
    ASSERT_TRUE(sameBits(a->site_xpos, b->site_xpos, 3 * m->nsite));
  }
  // The feet were on the floor: the contact solver took part.
  EXPECT_GT(contacts_seen, 100);
}

TEST(SplitStep, AnUnstableStateIsReportedByTheFirstHalf) {
  test::HumanFixture f;
  auto world = standingWorld(f);
  world->data()->qvel[0] = 1e11;  // beyond MuJoCo's mjMAXVAL: mj_checkVel warns and resets
  std::string error;
  EXPECT_FALSE(world->beginStep(error));
  EXPECT_NE(error.find("unstable"), std::string::npos) << error;
}

}  // namespace
}  // namespace armswing
