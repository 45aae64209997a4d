#include "experiment/joint_reference.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "model/human_model.hpp"
#include "sim/mujoco_support.hpp"

namespace armswing::experiment {

namespace {

// A unit axis as text: "−y", "+x", or its three components when it is not a frame axis.
std::string axisText(const double* a) {
  const char* names = "xyz";
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(a[k]) - 1.0) < 1e-9) return std::string(a[k] > 0 ? "+" : "−") + names[k];
  }
  char text[64];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", a[0], a[1], a[2]);
  return text;
}

}  // namespace

std::string jointReferenceMarkdown() {
  const model::HumanModel human = model::buildHumanModel(model::BodyParams{});
  const sim::ModelPtr m = sim::loadModelFromString(human.mjcf);
  constexpr double kDeg = 180.0 / std::numbers::pi;
  std::string out = "| joint | axis | range, deg | torque limit, N·m | positive |\n|---|---|---|---|---|\n";
  for (const model::JointSpec& j : human.joints) {
    const int id = mj_name2id(m.get(), mjOBJ_JOINT, j.name.c_str());
    if (id < 0) throw std::logic_error("joint '" + j.name + "' is not in the compiled model");
    char row[256];
    std::snprintf(row, sizeof row, "| `%s` | %s | %.0f … %.0f | %.0f | %s |\n", j.name.c_str(),
                  axisText(m->jnt_axis + 3 * id).c_str(), m->jnt_range[2 * id] * kDeg, m->jnt_range[2 * id + 1] * kDeg,
                  j.torque_limit_Nm, j.positive);
    out += row;
  }
  return out;
}

}  // namespace armswing::experiment
