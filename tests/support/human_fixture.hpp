// Shared test set-up: the default human model compiled by MuJoCo, posed in quiet standing with a
// reproducible random perturbation of q and q̇.
#pragma once

#include <gtest/gtest.h>

#include <random>

#include "experiment/standing_pose.hpp"
#include "model/human_model.hpp"
#include "sim/mujoco_support.hpp"

namespace armswing::test {

// The default human, with one mjData holding a perturbed standing state.
struct HumanFixture {
  model::HumanModel human = model::buildHumanModel({});
  sim::ModelPtr model = sim::loadModelFromString(human.mjcf);
  sim::DataPtr data{mj_makeData(model.get())};

  // Poses the body standing (feet 0.18 m apart), then perturbs every actuated joint by up to
  // `dq` rad and every velocity by up to `dv` (rad/s or m/s).
  explicit HumanFixture(unsigned seed = 1, double dq = 0.05, double dv = 0.3) {
    sim::installMujocoHandlers();
    mjModel* m = model.get();
    mjData* d = data.get();
    const double z = human.ankle_height_m + 0.92 * human.leg_length_m;
    experiment::solveStandingPose(m, d, {{0, 0.09, 0}, {0, -0.09, 0}, z});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 7; i < m->nq; ++i) d->qpos[i] += dq * u(rng);
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = dv * u(rng);
    mj_forward(m, d);
  }
};

}  // namespace armswing::test
