#include "experiment/study.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "experiment/batch.hpp"
#include "experiment/config.hpp"
#include "experiment/interrupt.hpp"
#include "experiment/study_table.hpp"

namespace armswing::experiment {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// The whole of a file, or "" when it cannot be read.
std::string readText(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// True when `run_dir` is a finished walk of `point`: its summary.json exists and its config.yaml
// is the point's config.
bool finishedRun(const fs::path& run_dir, const PreparedPoint& point) {
  return fs::exists(run_dir / "summary.json") && readText(run_dir / "config.yaml") == point.config_yaml;
}

// Why a point has no summary.json, from its walk's exit status (−1: never started).
std::string missingReason(const std::string& id, int exit_status) {
  if (exit_status < 0) return "not run: the study was interrupted before this point started";
  if (exit_status == 130) return "interrupted while walking";
  return "the walk process exited with status " + std::to_string(exit_status) +
         " and wrote no summary.json (see logs/" + id + ".log)";
}

// The table row of one point: id, varied values, then its run directory's measures.
ordered_json pointRow(const PreparedPoint& p, const fs::path& run_dir, int exit_status) {
  ordered_json row;
  row["point"] = p.point.id;
  for (const auto& [key, value] : p.point.values) row[key] = value;
  ordered_json m = runMetrics(run_dir.string(), exit_status);
  if (!m.contains("reason")) {
    m.erase("exit_status");
    m["status"] = exit_status < 0 ? "not_run" : "error";
    m["reason"] = missingReason(p.point.id, exit_status);
  }
  row.update(m);
  if (fs::exists(run_dir / "summary.json")) row.update(armMetrics(readSummary(run_dir.string())));
  return row;
}

// Refuses an out_dir that holds files but is no study (no study.json, no points/).
void checkOutDir(const fs::path& out) {
  if (!fs::exists(out)) return;
  if (!fs::is_directory(out)) throw std::invalid_argument("--out '" + out.string() + "' is a file; allowed: a directory");
  if (fs::is_empty(out) || fs::exists(out / "study.json") || fs::exists(out / "points")) return;
  throw std::invalid_argument("--out '" + out.string() +
                              "' exists and is not an armswing study directory (no study.json, no points/); choose another path");
}

// study.json's text: how the study was asked for, then the rows.
std::string studyJson(const StudyRequest& r, const ordered_json& rows) {
  ordered_json grids = ordered_json::array(), samples = ordered_json::array();
  for (const GridAxis& g : r.grids) grids.push_back({{"key", g.key}, {"values", g.values}});
  for (const SampleAxis& s : r.sample_axes) {
    samples.push_back(s.normal ? ordered_json{{"key", s.key}, {"distribution", "normal"}, {"mean", s.a}, {"sd", s.b}}
                               : ordered_json{{"key", s.key}, {"distribution", "uniform"}, {"low", s.a}, {"high", s.b}});
  }
  ordered_json j{{"config", r.config_path}, {"set", r.sets}, {"grid", grids}, {"sample", samples}};
  j["samples"] = r.sample_axes.empty() ? 0 : r.samples;
  j["seed"] = r.seed;
  j["points"] = rows;
  return j.dump(2) + "\n";
}

}  // namespace

std::vector<PreparedPoint> prepareStudy(const StudyRequest& request) {
  std::vector<PreparedPoint> out;
  for (const StudyPoint& point : studyPoints(request.grids, request.sample_axes, request.samples, request.seed)) {
    PreparedPoint p{point, request.sets, ""};
    std::vector<LabelledOverride> varied;
    for (size_t k = 0; k < point.values.size(); ++k) {
      const auto& [key, value] = point.values[k];
      const bool sampled = k >= point.values.size() - request.sample_axes.size();
      varied.push_back({key + "=" + value, "point " + point.id + ", " + (sampled ? "--sample " : "--grid ") + key});
      p.sets.push_back(key + "=" + value);
    }
    try {
      p.config_yaml = toYaml(loadConfig(request.config_path, request.sets, varied));
    } catch (const ConfigError& e) {
      // Relations between keys are checked without a source: name the point here.
      const std::string msg = e.what();
      if (msg.find(point.id) != std::string::npos) throw;
      throw ConfigError("point " + point.id + ": " + msg);
    }
    out.push_back(p);
  }
  return out;
}

StudyOutcome runStudy(const StudyRequest& request, const std::vector<PreparedPoint>& points, int parallel, bool resume,
                      bool progress) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = request.out_dir;
  checkOutDir(out);
  fs::create_directories(out / "points");
  StudyOutcome outcome;
  std::vector<BatchJob> jobs;
  std::vector<int> job_of(points.size(), -1);
  for (size_t i = 0; i < points.size(); ++i) {
    const fs::path run_dir = out / "points" / points[i].point.id;
    if (resume && finishedRun(run_dir, points[i])) {
      ++outcome.reused;
      continue;
    }
    BatchJob job{points[i].point.id, {}, run_dir.string()};
    if (!request.config_path.empty()) job.args = {"--config", request.config_path};
    for (const std::string& s : points[i].sets) job.args.insert(job.args.end(), {"--set", s});
    job_of[i] = static_cast<int>(jobs.size());
    jobs.push_back(job);
  }
  if (progress) {
    std::fprintf(stderr, "  study: %zu points, %d finished already, walking %zu\n", points.size(), outcome.reused,
                 jobs.size());
  }
  const std::vector<int> status = runBatch(jobs, parallel, (out / "logs").string(), progress);
  outcome.walked = static_cast<int>(jobs.size());
  outcome.rows = ordered_json::array();
  ordered_json timing = ordered_json::object();
  for (size_t i = 0; i < points.size(); ++i) {
    const fs::path run_dir = out / "points" / points[i].point.id;
    outcome.rows.push_back(pointRow(points[i], run_dir, job_of[i] < 0 ? 0 : status[job_of[i]]));
    const bool summarised = fs::exists(run_dir / "summary.json");
    timing[points[i].point.id] = {{"walked_now", job_of[i] >= 0},
                                  {"walk_wall_time_s", summarised ? readSummary(run_dir.string())["wall_time"] : nullptr}};
  }
  // Interrupted or not, the table lists every point, written whole.
  writeFileAtomically((out / "study.json").string(), studyJson(request, outcome.rows));
  writeFileAtomically((out / "study.csv").string(), toCsv(outcome.rows));
  outcome.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const ordered_json t{{"wall_time_s", outcome.wall_time}, {"walked", outcome.walked}, {"reused", outcome.reused},
                       {"jobs", parallel}, {"points", timing}};
  writeFileAtomically((out / "study_timing.json").string(), t.dump(2) + "\n");
  if (interruptRequested()) throw Interrupted();
  return outcome;
}

}  // namespace armswing::experiment
