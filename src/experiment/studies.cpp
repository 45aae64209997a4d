#include "experiment/studies.hpp"


#include <cmath>
#include <filesystem>
#include <sstream>

#include "experiment/batch.hpp"
#include "experiment/config.hpp"
#include "experiment/interrupt.hpp"
#include "experiment/plan_cache.hpp"
#include "experiment/study_points.hpp"
#include "experiment/study_table.hpp"

namespace armswing::experiment {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// Numeric value of a JSON entry (NaN for null or missing).
double num(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

// One claim: name, measured figure(s), the bound, pass.
ordered_json claim(const std::string& what, double value, const std::string& bound, bool pass) {
  return {{"claim", what}, {"value", value}, {"bound", bound}, {"pass", pass}};
}

// The floors of the "same tracking" claims. The moment torque lies in the task null space of the
// controller's model, so there the task accelerations with the moment free and zero are equal;
// the walks can differ only through what that model leaves out, MuJoCo's soft contacts, whose
// soles sink about 0.1 mm. So a difference in RMS position error above 0.1 mm, or in RMS
// orientation error above the tilt 0.1 mm makes across a 0.26 m sole (0.02°), is more than the
// contacts explain. Relative part: 10 % of the free walk's own RMS error.
constexpr double kSameTrackingFloor_m = 1e-4, kSameTrackingFloor_deg = 0.02;

// The checks for one gait, comparing its free and zero runs.
ordered_json claimsFor(const ordered_json& free, const ordered_json& zero) {
  ordered_json out = ordered_json::array();
  for (const auto& [name, run] : {std::pair<const char*, const ordered_json&>{"free", free}, {"zero", zero}}) {
    const bool finished = run.value("status", "") == "finished";
    out.push_back(claim(std::string(name) + ": the walk finished", finished ? 1.0 : 0.0, "status finished", finished));
  }
  const double dropped = num(zero, "moment_level_dropped_ticks");
  out.push_back(claim("zero: ticks with the moment level dropped", dropped, "== 0", dropped == 0.0));
  const double ratio = num(zero, "stance_moment_z_rms_Nm") / num(free, "stance_moment_z_rms_Nm");
  out.push_back(claim("zero: RMS stance |m_z| / free's", ratio, "<= 0.10", ratio <= 0.10));
  const double c = num(zero, "corr_shoulder_left_right");
  out.push_back(claim("zero: corr(left, right shoulder flexion)", c, "<= -0.8", c <= -0.8));
  for (const char* k : {"corr_shoulder_left_hip_right", "corr_shoulder_right_hip_left"}) {
    const double v = num(zero, k);
    out.push_back(claim(std::string("zero: ") + k, v, ">= +0.6", v >= 0.6));
  }
  for (const char* k : {"shoulder_range_left_deg", "shoulder_range_right_deg"}) {
    const double r = num(free, k) / num(zero, k);
    out.push_back(claim(std::string("free/zero ") + k, r, "<= 1/3", r <= 1.0 / 3.0));
  }
  for (const auto& [k, v] : free.items()) {
    if (k.rfind("rms_", 0) != 0) continue;
    const bool metres = k.find("_m") == k.size() - 2;
    const double f = num(free, k.c_str()), z = num(zero, k.c_str()), diff = std::abs(z - f);
    const double allowed = std::max(0.1 * std::abs(f), metres ? kSameTrackingFloor_m : kSameTrackingFloor_deg);
    out.push_back(claim("same tracking: |zero − free| " + k, diff,
                        "<= max(10 %, " + std::string(metres ? "0.1 mm" : "0.02 deg") + ")", diff <= allowed));
  }
  return out;
}

}  // namespace

nlohmann::json reproduce(const std::string& config_dir, const std::string& out_dir, int parallel, bool progress) {
  const std::vector<std::string> gaits = {"static", "dynamic"}, conditions = {"free", "zero"};
  // Every free walk first: each zero walk then finds its gait's plan in the plan cache (the foot
  // moment is a key the plan does not depend on), so the four walks plan twice. Job of (gait g,
  // condition c): c · gaits + g.
  std::vector<BatchJob> jobs;
  const std::string plan_cache = (fs::path(out_dir) / kPlanCacheDir).string();
  for (const std::string& cond : conditions) {
    for (const std::string& gait : gaits) {
      const std::string path = (fs::path(config_dir) / (gait + ".yaml")).string();
      const std::string set = "control.foot_moment=" + cond;
      loadConfig(path, {set});  // bad presets stop here, before any walk
      jobs.push_back({gait + "_" + cond, {"--config", path, "--set", set, "--plan-cache", plan_cache},
                      (fs::path(out_dir) / (gait + "_" + cond)).string()});
    }
  }
  fs::create_directories(out_dir);
  const std::vector<int> status = runBatch(jobs, parallel, (fs::path(out_dir) / "logs").string(), progress);
  ordered_json comparison;
  comparison["steady_state"] = "steps 3 to N-2 (the first two and the last two steps excluded)";
  for (size_t gi = 0; gi < gaits.size(); ++gi) {
    const std::string& gait = gaits[gi];
    ordered_json g;
    for (size_t ci = 0; ci < conditions.size(); ++ci) {
      const std::string& cond = conditions[ci];
      const size_t i = ci * gaits.size() + gi;
      g[cond] = runMetrics(jobs[i].out_dir, status[i]);
      g[cond]["peak_torque_Nm"] = fs::exists(fs::path(jobs[i].out_dir) / "summary.json")
                                      ? readSummary(jobs[i].out_dir)["peak_torque_Nm"]
                                      : nlohmann::json(nullptr);
    }
    g["claims"] = claimsFor(g["free"], g["zero"]);
    comparison[gait] = g;
  }
  if (interruptRequested()) throw Interrupted();  // the finished run directories stay
  writeFileAtomically((fs::path(out_dir) / "comparison.json").string(), comparison.dump(2) + "\n");
  return comparison;
}

int failedClaims(const nlohmann::json& comparison) {
  int failed = 0;
  for (const char* gait : {"static", "dynamic"}) {
    if (!comparison.contains(gait)) continue;
    for (const auto& c : comparison[gait]["claims"]) failed += c["pass"].get<bool>() ? 0 : 1;
  }
  return failed;
}

std::string claimsTable(const nlohmann::json& comparison) {
  std::ostringstream out;
  for (const char* gait : {"static", "dynamic"}) {
    if (!comparison.contains(gait)) continue;
    for (const auto& c : comparison[gait]["claims"]) {
      char line[200];
      std::snprintf(line, sizeof(line), "  %-7s %-4s %-58s %9.4g  (%s)\n", gait, c["pass"].get<bool>() ? "PASS" : "FAIL",
                    c["claim"].get<std::string>().c_str(), c["value"].is_number() ? c["value"].get<double>() : NAN,
                    c["bound"].get<std::string>().c_str());
      out << line;
    }
  }
  return out.str();
}

}  // namespace armswing::experiment
