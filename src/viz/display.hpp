// How the human is shown, shared by the offscreen renderer and the live viewer: the display
// model (the simulated model with a checkered floor, a sky and a body-sized scene extent), and a
// free camera and sun that follow the pelvis along x. Display only: no physics is changed.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "experiment/config.hpp"
#include "model/human_model.hpp"
#include "sim/mujoco_support.hpp"

namespace armswing::viz {

// The MJCF with a sky gradient and a checkered floor material (0.5 m squares) spliced in;
// unchanged if its layout is not the expected one.
std::string withDisplayAssets(std::string mjcf);

// The model `config` simulates (floor patch placed, its timestep and friction), decorated by
// withDisplayAssets, with stat.extent/center set to the body's size (2 × height, centred at half
// height) so the depth range and the shadow map fit the human rather than the parked floor boxes,
// and the floor plane drawn as one quad per checker square (its size[2], a drawing-only value).
// Same nq and qpos layout as sim::World's model. Throws sim::MujocoError if MuJoCo rejects it.
sim::ModelPtr makeDisplayModel(const model::HumanModel& human, const experiment::Config& config);

// A MuJoCo free camera that tracks the pelvis along x (forward) at a fixed side offset and height.
struct CameraView {
  // Free-camera azimuth (90: looking along +y, from the human's right) and elevation (< 0: from above), deg.
  double azimuth_deg = 90.0, elevation_deg = -10.0;
  // Distance from the point looked at, m.
  double distance_m = 3.0;
  // The point looked at: y and z fixed, x the pelvis', m.
  double lookat_y_m = 0.0, lookat_z_m = 0.9;
};

// Points `camera` (made free) at the pelvis' x (body `pelvis_body`, from data.xpos, so kinematics
// must be current) as `view` says, and moves the directional lights (the sun) over the pelvis in
// x and y: their shadow map covers only stat.extent around them.
void followPelvis(const mjModel& model, mjData& data, int pelvis_body, const CameraView& view, mjvCamera& camera);

// "foot moment free" / "foot moment zero" / "foot moment limit 5 N m" for a config.
std::string conditionLabel(const experiment::Config& config);

}  // namespace armswing::viz
