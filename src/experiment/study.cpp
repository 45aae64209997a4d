#include "experiment/study.hpp"


#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "experiment/batch.hpp"
#include "experiment/config.hpp"
#include "experiment/interrupt.hpp"
#include "experiment/plan_cache.hpp"
#include "experiment/slurm_array.hpp"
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
  if (exit_status == kTimedOutStatus) return "timed out: the walk ran past --timeout and was stopped (see logs/" + id + ".log)";
  return "the walk process exited with status " + std::to_string(exit_status) +
         " and wrote no summary.json (see logs/" + id + ".log)";
}

// The table row of one point: id, varied values, then its run directory's measures.
ordered_json pointRow(const PreparedPoint& p, const fs::path& run_dir, const WalkEnd& end) {
  ordered_json row;
  row["point"] = p.point.id;
  for (const auto& [key, value] : p.point.values) row[key] = value;
  ordered_json m = runMetrics(run_dir.string(), end.exit_status);
  if (!m.contains("reason")) {
    m.erase("exit_status");
    const bool not_run = end.exit_status < 0 && (end.reason.empty() || end.reason.rfind("not run", 0) == 0);
    m["status"] = not_run ? "not_run" : end.exit_status == kTimedOutStatus ? "timed_out" : "error";
    m["reason"] = end.reason.empty() ? missingReason(p.point.id, end.exit_status) : end.reason;
  }
  row.update(m);
  if (fs::exists(run_dir / "summary.json")) {
    const nlohmann::json summary = readSummary(run_dir.string());
    row.update(gaitMetrics(summary));
    row.update(armMetrics(summary));
  }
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
      const std::string option = sampled ? std::string("--sample ") : request.grid_option + " ";
      const bool named_alone = !sampled && request.grid_option != "--grid";
      varied.push_back({key + "=" + value, (named_alone ? "" : "point " + point.id + ", ") + option + key});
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

namespace {

// The walks a study still has to do: every point, or with `resume` those without a finished run
// directory. `job_of[i]`: point i's index in the result, −1 where its run directory is kept.
std::vector<BatchJob> pendingWalks(const StudyRequest& request, const std::vector<PreparedPoint>& points, bool resume,
                                   std::vector<int>& job_of) {
  std::vector<BatchJob> jobs;
  job_of.assign(points.size(), -1);
  for (size_t i = 0; i < points.size(); ++i) {
    const fs::path run_dir = fs::path(request.out_dir) / "points" / points[i].point.id;
    if (resume && finishedRun(run_dir, points[i])) continue;
    BatchJob job{points[i].point.id, {}, run_dir.string()};
    if (!request.config_path.empty()) job.args = {"--config", request.config_path};
    for (const std::string& s : points[i].sets) job.args.insert(job.args.end(), {"--set", s});
    // Points that differ only in keys the plan does not depend on walk one plan, planned once.
    job.args.insert(job.args.end(), {"--plan-cache", (fs::path(request.out_dir) / kPlanCacheDir).string()});
    job_of[i] = static_cast<int>(jobs.size());
    jobs.push_back(job);
  }
  return jobs;
}

// Walks `jobs` on the backend: how each ended.
std::vector<WalkEnd> walkOn(const StudyBackend& backend, const std::vector<BatchJob>& jobs, const fs::path& out,
                            bool progress) {
  if (backend.slurm) return runSlurmArray(jobs, out.string(), backend.slurm_options, backend.timeout_s, progress);
  std::vector<WalkEnd> ends;
  for (int status : runBatch(jobs, backend.parallel, (out / "logs").string(), progress, backend.timeout_s)) {
    ends.push_back({status, ""});
  }
  return ends;
}

}  // namespace

std::string writeStudySlurmScript(const StudyRequest& request, const std::vector<PreparedPoint>& points,
                                  const StudyBackend& backend, bool resume) {
  checkOutDir(request.out_dir);
  std::vector<int> job_of;
  const std::vector<BatchJob> jobs = pendingWalks(request, points, resume, job_of);
  checkSlurmArray(jobs, backend.slurm_options);
  fs::create_directories(fs::path(request.out_dir) / "points");
  return writeSlurmArray(jobs, request.out_dir, backend.slurm_options, backend.timeout_s).script;
}

StudyOutcome runStudy(const StudyRequest& request, const std::vector<PreparedPoint>& points,
                      const StudyBackend& backend, bool resume, bool progress) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out = request.out_dir;
  checkOutDir(out);
  StudyOutcome outcome;
  std::vector<int> job_of;
  const std::vector<BatchJob> jobs = pendingWalks(request, points, resume, job_of);
  if (backend.slurm) checkSlurmArray(jobs, backend.slurm_options);
  fs::create_directories(out / "points");
  outcome.reused = static_cast<int>(points.size() - jobs.size());
  if (progress) {
    std::fprintf(stderr, "  study: %zu point%s, %d finished already, walking %zu%s\n", points.size(),
                 points.size() == 1 ? "" : "s", outcome.reused, jobs.size(), backend.slurm ? " on Slurm" : "");
  }
  const std::vector<WalkEnd> ends = walkOn(backend, jobs, out, progress);
  outcome.walked = static_cast<int>(jobs.size());
  outcome.rows = ordered_json::array();
  ordered_json timing = ordered_json::object();
  for (size_t i = 0; i < points.size(); ++i) {
    const fs::path run_dir = out / "points" / points[i].point.id;
    outcome.rows.push_back(pointRow(points[i], run_dir, job_of[i] < 0 ? WalkEnd{0, ""} : ends[job_of[i]]));
    const bool summarised = fs::exists(run_dir / "summary.json");
    timing[points[i].point.id] = {{"walked_now", job_of[i] >= 0},
                                  {"walk_wall_time_s", summarised ? readSummary(run_dir.string())["wall_time"] : nullptr}};
  }
  // Interrupted or not, the table lists every point, written whole.
  writeFileAtomically((out / "study.json").string(), studyJson(request, outcome.rows));
  writeFileAtomically((out / "study.csv").string(), toCsv(outcome.rows));
  outcome.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const ordered_json t{{"wall_time_s", outcome.wall_time}, {"walked", outcome.walked}, {"reused", outcome.reused},
                       {"backend", backend.slurm ? "slurm" : "local"},
                       {"jobs", backend.slurm ? backend.slurm_options.max_running : backend.parallel},
                       {"timeout_s", backend.timeout_s}, {"points", timing}};
  writeFileAtomically((out / "study_timing.json").string(), t.dump(2) + "\n");
  if (interruptRequested()) throw Interrupted();
  return outcome;
}

}  // namespace armswing::experiment
