#include "viz/snapshot_placement.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "viz/errors.hpp"

namespace armswing::viz {

namespace {

// One camera preset: name, azimuth, elevation (deg), distance and look-at height over body height.
struct Preset {
  const char* name;
  double azimuth_deg, elevation_deg, distance_per_height, lookat_per_height;
};

// The presets (azimuth 90: looking along +y, from the walker's right; 180: from the front).
constexpr Preset kPresets[] = {{"oblique", 125.0, -8.0, 1.55, 0.5},
                               {"side", 90.0, -6.0, 1.55, 0.48},
                               {"front", 180.0, -6.0, 1.55, 0.5},
                               {"top", 90.0, -89.0, 1.6, 0.3},
                               {"follow", 30.0, -18.0, 1.7, 0.45}};

// "start", "middle", "end" poses of a phase, with captions (marked when not from the steady state).
SnapshotPlan threePoses(const SupportPhase& p, const std::string& what, bool steady = true) {
  SnapshotPlan plan;
  plan.times = {p.t_start, 0.5 * (p.t_start + p.t_end), p.t_end};
  for (const char* moment : {"start", "middle", "end"}) {
    plan.captions.push_back(p.support + " stance " + moment + (steady ? "" : " (not steady state)"));
  }
  char span[96];
  std::snprintf(span, sizeof span, " of step %d (t = %.2f to %.2f s)", p.step, p.t_start, p.t_end);
  plan.what = what + span;
  return plan;
}

}  // namespace

const std::vector<std::string>& cameraPresetNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Preset& p : kPresets) n.emplace_back(p.name);
    return n;
  }();
  return names;
}

CameraView cameraPreset(const Run& run, const std::string& name) {
  const double h = run.config.body.height_m;
  for (const Preset& p : kPresets) {
    if (name == p.name) return CameraView{p.azimuth_deg, p.elevation_deg, p.distance_per_height * h, 0.0, p.lookat_per_height * h};
  }
  std::string allowed;
  for (const std::string& n : cameraPresetNames()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw InputError("--camera '" + name + "': allowed: " + allowed);
}

SnapshotPlan planSnapshots(const Run& run, const std::vector<double>& at, int step) {
  if (!at.empty()) {
    SnapshotPlan plan;
    for (double t : at) {
      if (!(t >= run.times.front() && t <= run.times.back())) {
        char msg[160];
        std::snprintf(msg, sizeof msg, "--at %g: outside the run (t = %.2f to %.2f s)", t, run.times.front(), run.times.back());
        throw InputError(msg);
      }
      const SupportPhase* phase = run.phaseAt(t);
      plan.times.push_back(t);
      plan.captions.push_back(phase ? phase->support + " support" : std::string());
    }
    plan.what = std::to_string(at.size()) + " pose" + (at.size() == 1 ? "" : "s") + " at the given times";
    return plan;
  }
  if (step > 0) {
    for (const SupportPhase& p : run.phases) {
      if (p.step == step && p.support != "double") return threePoses(p, p.support + " stance");
    }
    throw InputError("--step " + std::to_string(step) + ": the run has no single support in step " + std::to_string(step) +
                     " (it has steps up to " + std::to_string(run.phases.empty() ? 0 : run.phases.back().step) + ")");
  }
  const int first = 3, last = run.config.gait.steps - 2;
  const double middle = 0.5 * (first + last);
  const SupportPhase* best = nullptr;
  const SupportPhase* first_left = nullptr;
  for (const SupportPhase& p : run.phases) {
    if (p.support != "left") continue;
    if (!first_left) first_left = &p;
    if (p.step < first || p.step > last) continue;
    if (!best || std::abs(p.step - middle) < std::abs(best->step - middle)) best = &p;
  }
  if (best) return threePoses(*best, "left stance from the middle of the steady state");
  if (!first_left) {
    throw InputError(run.dir + "/timeseries.csv: no left single support (did the walk fall before its first step?)");
  }
  return threePoses(*first_left, "NOT steady state (the run has no left stance in steps 3 … N−2): its first left stance",
                    false);
}

std::string endingBanner(const std::string& run_dir, bool with_reason) {
  std::ifstream f(std::filesystem::path(run_dir) / "summary.json");
  if (!f) return "";
  const nlohmann::json s = nlohmann::json::parse(f, nullptr, false);
  if (!s.is_object() || !s.contains("status") || s["status"] == "finished") return "";
  std::string status = s["status"].is_string() ? s["status"].get<std::string>() : "unknown";
  for (char& c : status) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  char when[48] = "";
  if (s.contains("sim_time") && s["sim_time"].is_number()) std::snprintf(when, sizeof when, " at t = %.2f s", s["sim_time"].get<double>());
  const std::string reason = s.contains("reason") && s["reason"].is_string() ? s["reason"].get<std::string>() : "";
  return status + when + (reason.empty() || !with_reason ? "" : ": " + reason);
}

}  // namespace armswing::viz
