// The initial quiet-standing configuration: both soles flat on the floor at given positions,
// the pelvis upright at a given height, and the whole-body COM above the feet's midpoint.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

namespace armswing::experiment {

// What the standing pose must satisfy (W, m).
struct StandingTarget {
  // Sole-centre positions, feet flat and pointing along +x.
  Eigen::Vector3d p_W_soleL, p_W_soleR;
  // Pelvis (hip-joint midpoint) height.
  double z_W_pelvis;
};

// Writes into d->qpos a pose meeting `target`, starting from the arm/trunk angles already in
// d->qpos; returns the largest residual (m or rad). Uses the leg joints and the pelvis x, y.
double solveStandingPose(const mjModel* m, mjData* d, const StandingTarget& target);

}  // namespace armswing::experiment
