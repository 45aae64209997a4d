// `armswing model`: the human model as MJCF for MuJoCo's own tools, for a body given by body.*
// keys, or for the body of a run directory with poses of that run as MJCF keyframes (so that a
// pose of a walk opens in MuJoCo's `simulate`, whose Key list loads it).
#pragma once

#include <string>
#include <vector>

namespace armswing::experiment {

// What `model` writes, and a line saying what it is.
struct ModelExport {
  // The complete MJCF document (human, floor, and any keyframes).
  std::string mjcf;
  // e.g. "male 1.75 m 73.0 kg, 26 actuated joints, 3 keyframes from runs/walk".
  std::string description;
};

// The model of the body `sets` give (only body.* keys: any other is a ConfigError naming the
// allowed ones). With `run_dir`, the body is the run's (config.yaml; `sets` must then be empty)
// and each time of `at` (s) becomes a keyframe named "t=<time>" holding qpos.csv's nearest sample;
// std::invalid_argument names a missing file, an empty `at` or a time outside the run. MuJoCo
// must accept the document (MujocoError otherwise).
ModelExport exportModel(const std::vector<std::string>& sets, const std::string& run_dir, const std::vector<double>& at);

}  // namespace armswing::experiment
