// Where pictures of a run look, and when: the camera presets of snapshots and videos, the poses
// the snapshots draw (given times, a step's single support, or by default a left stance from the
// middle of the steady state), and the banner a run that did not finish carries.
#pragma once

#include <string>
#include <vector>

#include "viz/display.hpp"
#include "viz/renderer.hpp"

namespace armswing::viz {

// The camera preset names: oblique (front-right, the snapshots' default), side (from the right,
// the video's default), front, top, follow (from behind and above). Every one follows the pelvis in x.
const std::vector<std::string>& cameraPresetNames();

// The preset `name` framed for the run's body height; InputError naming the allowed names.
CameraView cameraPreset(const Run& run, const std::string& name);

// The poses the snapshots draw: times (s) with each tile's caption lines, and what was chosen.
struct SnapshotPlan {
  // The poses' times, s (each drawn at the nearest qpos sample).
  std::vector<double> times;
  // Each tile's left caption (under the condition line).
  std::vector<std::string> captions;
  // What the poses are, for the console: "left stance of step 9 (t = 4.50 to 4.95 s)".
  std::string what;
};

// `at` given: those times, in order (InputError when one lies outside the run). Else `step` > 0:
// the start, middle and end of that step's single support (InputError when it has none). Else the
// left single support nearest the middle of the steady state (steps 3 … N−2); a run that has
// none there gets its first left single support, said in `what`.
SnapshotPlan planSnapshots(const Run& run, const std::vector<double>& at, int step);

// A run that did not finish: "FELL at t = 3.21 s" (or FAILED / INFEASIBLE) from its summary.json,
// and with `with_reason` ": <reason>" after it; "" when it finished or has no summary.
std::string endingBanner(const std::string& run_dir, bool with_reason);

}  // namespace armswing::viz
