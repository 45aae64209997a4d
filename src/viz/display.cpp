#include "viz/display.hpp"

#include <cstdio>

#include "sim/world.hpp"

namespace armswing::viz {

namespace {

// Display-only assets spliced into the MJCF: a sky gradient and a checkered floor (0.5 m squares),
// so motion reads against the ground. Physics is untouched: materials carry no dynamics.
constexpr const char* kDisplayAssets =
    "  <asset>\n"
    "    <texture name=\"viz_sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.95 0.96 0.98\""
    " rgb2=\"0.62 0.70 0.80\" width=\"256\" height=\"256\"/>\n"
    "    <texture name=\"viz_floor\" type=\"2d\" builtin=\"checker\" rgb1=\"1 1 1\" rgb2=\"0.8 0.82 0.8\""
    " width=\"256\" height=\"256\"/>\n"
    "    <material name=\"viz_floor\" texture=\"viz_floor\" texrepeat=\"1 1\" texuniform=\"true\"/>\n"
    "  </asset>\n";

// Side of the floor's checker squares, m (the texture's texuniform repeat).
constexpr double kFloorSquare_m = 0.5;

}  // namespace

std::string withDisplayAssets(std::string mjcf) {
  const std::string floor_tag = "<geom name=\"" + std::string(model::names::kFloorGeom) + "\" ";
  const size_t floor = mjcf.find(floor_tag);
  const size_t worldbody = mjcf.find("<worldbody>");
  if (floor == std::string::npos || worldbody == std::string::npos || worldbody > floor) return mjcf;
  mjcf.insert(floor + floor_tag.size(), "material=\"viz_floor\" ");
  mjcf.insert(worldbody, kDisplayAssets);
  return mjcf;
}

sim::ModelPtr makeDisplayModel(const model::HumanModel& human, const experiment::Config& c) {
  const sim::World world(sim::loadModelFromString(withDisplayAssets(human.mjcf)),
                         sim::WorldOptions{c.ground.friction, c.sim.timestep, c.ground.patch_friction,
                                           c.ground.patch_start, c.ground.patch_length});
  sim::ModelPtr model(mj_copyModel(nullptr, world.model()));
  if (!model) throw sim::MujocoError("cannot copy the display model");
  // Display scale of the body, not of the parked floor boxes (z = -100 m): MuJoCo derives the
  // depth range and the shadow map's extent from it, which a 155 m "scene" makes coarse.
  model->stat.extent = 2.0 * c.body.height_m;
  model->stat.center[0] = model->stat.center[1] = 0.0;
  model->stat.center[2] = 0.5 * c.body.height_m;
  // The plane's third size is only its drawing grid: 0.1 m makes 1000 x 1000 quads, drawn twice a
  // frame (the shadow map too), a third of a video frame's time under software OpenGL; one quad per
  // checker square looks the same.
  const int floor = mj_name2id(model.get(), mjOBJ_GEOM, model::names::kFloorGeom);
  if (floor >= 0 && model->geom_type[floor] == mjGEOM_PLANE) model->geom_size[3 * floor + 2] = kFloorSquare_m;
  return model;
}

void followPelvis(const mjModel& model, mjData& data, int pelvis_body, const CameraView& view, mjvCamera& camera) {
  for (int i = 0; i < model.nlight; ++i) {
    if (!model.light_directional[i]) continue;
    data.light_xpos[3 * i] = data.xpos[3 * pelvis_body];
    data.light_xpos[3 * i + 1] = data.xpos[3 * pelvis_body + 1];
  }
  camera.type = mjCAMERA_FREE;
  camera.lookat[0] = data.xpos[3 * pelvis_body];
  camera.lookat[1] = view.lookat_y_m;
  camera.lookat[2] = view.lookat_z_m;
  camera.distance = view.distance_m;
  camera.azimuth = view.azimuth_deg;
  camera.elevation = view.elevation_deg;
}

std::string conditionLabel(const experiment::Config& config) {
  std::string label = "foot moment " + experiment::toString(config.control.foot_moment);
  if (config.control.foot_moment == experiment::FootMomentMode::Limit) {
    char bound[32];
    std::snprintf(bound, sizeof(bound), " %.3g N m", config.control.foot_moment_limit);
    label += bound;
  }
  if (config.control.foot_moment == experiment::FootMomentMode::Share) {
    char share[32];
    std::snprintf(share, sizeof(share), " %.0f %%", 100.0 * config.control.foot_moment_share);
    label += share;
  }
  return label;
}

}  // namespace armswing::viz
