#include "experiment/model_export.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "experiment/config.hpp"
#include "model/human_model.hpp"
#include "sim/mujoco_support.hpp"

namespace armswing::experiment {

namespace fs = std::filesystem;

namespace {

// Refuses every --set that is not a body.* key.
void checkBodyKeys(const std::vector<std::string>& sets) {
  for (const std::string& set : sets) {
    std::string_view key(set);
    key.remove_prefix(std::min(key.find_first_not_of(" \t"), key.size()));
    key = key.substr(0, key.find('='));
    if (key.starts_with("body.")) continue;
    std::string body_keys;
    for (const std::string& name : configKeyNames())
      if (name.starts_with("body.")) body_keys += " " + name;
    throw ConfigError("--set '" + set + "': key '" + std::string(key) +
                      "' does not shape the model; `model` takes only body.* keys:" + body_keys);
  }
}

// qpos.csv of a run: each row's time and its values (after the time column).
struct QposRows {
  std::vector<double> times;
  std::vector<std::string> values;
};

// Reads `path`; std::invalid_argument when it is missing or has no rows.
QposRows readQposRows(const fs::path& path) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument("'" + path.string() + "': no such file (not an armswing run directory?)");
  QposRows rows;
  std::string line;
  std::getline(f, line);  // header
  while (std::getline(f, line)) {
    const size_t comma = line.find(',');
    if (comma == std::string::npos) continue;
    rows.times.push_back(std::stod(line.substr(0, comma)));
    std::string v = line.substr(comma + 1);
    for (char& c : v) c = c == ',' ? ' ' : c;
    rows.values.push_back(v);
  }
  if (rows.times.empty()) throw std::invalid_argument("'" + path.string() + "' has no rows");
  return rows;
}

// The keyframes of `at` from the run's rows, as MJCF.
std::string keyframesXml(const QposRows& rows, const std::vector<double>& at, const std::string& run_dir) {
  std::string xml = "  <keyframe>\n";
  for (double t : at) {
    if (!(t >= rows.times.front() && t <= rows.times.back())) {
      char msg[200];
      std::snprintf(msg, sizeof msg, "--at %g: outside the run %s (t = %.2f to %.2f s)", t, run_dir.c_str(),
                    rows.times.front(), rows.times.back());
      throw std::invalid_argument(msg);
    }
    size_t best = 0;
    for (size_t i = 1; i < rows.times.size(); ++i)
      if (std::abs(rows.times[i] - t) < std::abs(rows.times[best] - t)) best = i;
    char head[96];
    std::snprintf(head, sizeof head, "    <key name=\"t=%.2f\" time=\"%.4f\" qpos=\"", rows.times[best], rows.times[best]);
    xml += head + rows.values[best] + "\"/>\n";
  }
  return xml + "  </keyframe>\n";
}

}  // namespace

ModelExport exportModel(const std::vector<std::string>& sets, const std::string& run_dir, const std::vector<double>& at) {
  checkBodyKeys(sets);
  if (!run_dir.empty() && !sets.empty()) {
    throw std::invalid_argument("--keyframes takes the body from " + run_dir + "/config.yaml: leave out --set");
  }
  if (!run_dir.empty() && at.empty()) throw std::invalid_argument("--keyframes needs --at T1,T2,... (s)");
  if (run_dir.empty() && !at.empty()) throw std::invalid_argument("--at needs --keyframes RUN_DIR");
  const fs::path config_path = fs::path(run_dir) / "config.yaml";
  if (!run_dir.empty() && !fs::exists(config_path)) {
    throw std::invalid_argument("'" + config_path.string() + "': no such file (not an armswing run directory?)");
  }
  const Config config = run_dir.empty() ? loadConfig("", sets) : loadConfig(config_path.string(), {});
  const model::HumanModel human = model::buildHumanModel(config.body);
  ModelExport out{human.mjcf, ""};
  if (!run_dir.empty()) {
    const size_t end = out.mjcf.rfind("</mujoco>");
    out.mjcf.insert(end, keyframesXml(readQposRows(fs::path(run_dir) / "qpos.csv"), at, run_dir));
  }
  sim::loadModelFromString(out.mjcf);  // MuJoCo must accept it before it is written
  char text[160];
  std::snprintf(text, sizeof text, "%s %.2f m %.1f kg, %zu actuated joints", std::string(model::toString(config.body.sex)).c_str(),
                config.body.height_m, config.body.mass_kg, human.joints.size());
  out.description = text;
  if (!run_dir.empty()) out.description += ", " + std::to_string(at.size()) + " keyframes from " + run_dir;
  return out;
}

}  // namespace armswing::experiment
