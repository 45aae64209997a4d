// `armswing study` on the local backend: every point of grids × samples walked (on the local
// cores, as child processes) into DIR/points/<id>/, one table DIR/study.csv and study.json of
// their steady-state measures, DIR/study_timing.json with the wall times; --resume walks only
// the points that have no finished run directory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/slurm_script.hpp"
#include "experiment/study_points.hpp"

namespace armswing::experiment {

// What a study is asked to do.
struct StudyRequest {
  // The base config file ("" for defaults) and the --set overrides every point gets first.
  std::string config_path;
  std::vector<std::string> sets;
  // The varied keys: grids multiplied, samples crossed with them.
  std::vector<GridAxis> grids;
  std::vector<SampleAxis> sample_axes;
  // Number of samples and their seed.
  int samples = 0;
  std::uint64_t seed = 1;
  // The study directory.
  std::string out_dir;
  // The option the grids came from, as bad values are named: "--grid" (with the point's id) for
  // `study`, "--vary" (the option alone) for `sweep`.
  std::string grid_option = "--grid";
};

// A point made ready to walk: its id and values, every --set of its walk, its config as YAML.
struct PreparedPoint {
  // Id and varied values.
  StudyPoint point;
  // The request's --set overrides, then key=value for each varied key.
  std::vector<std::string> sets;
  // toYaml of the point's config: what its run directory's config.yaml holds once walked.
  std::string config_yaml;
};

// Where and how a study's walks run.
struct StudyBackend {
  // False: child processes on this machine's cores; true: a Slurm job array (slurm_array.hpp).
  bool slurm = false;
  // Local backend: walks at once.
  int parallel = 1;
  // Wall-time limit of one walk, s (0: none); a walk past it is stopped and its row says so.
  double timeout_s = 0.0;
  // Slurm backend: how the array is cut and submitted.
  SlurmOptions slurm_options;
};

// What a study did.
struct StudyOutcome {
  // The table: one row per point (study.json's "points").
  nlohmann::ordered_json rows;
  // Points walked now, and points whose finished run directory was kept (--resume).
  int walked = 0, reused = 0;
  // Wall time of the whole study, s.
  double wall_time = 0.0;
};

// Builds every point and validates its config (loadConfig), before anything is written. Throws
// ConfigError naming the point, the key, the value and what is allowed.
std::vector<PreparedPoint> prepareStudy(const StudyRequest& request);

// Walks the points on `backend` (with `resume`, only those without a finished run directory whose
// config.yaml equals the point's), then writes study.csv, study.json and study_timing.json
// atomically. A point that falls, fails, times out or whose walk crashes is a row with its status
// and reason. Both backends write the same run directories, so the same table. Throws
// std::invalid_argument when out_dir holds something that is not a study (before writing),
// std::runtime_error when an output cannot be written or the Slurm submission fails, Interrupted
// after SIGINT/SIGTERM (the table then lists unwalked points as "not_run").
StudyOutcome runStudy(const StudyRequest& request, const std::vector<PreparedPoint>& points,
                      const StudyBackend& backend, bool resume, bool progress);

// --dry-run on the Slurm backend: writes DIR/slurm/array.sbatch and points.tsv for the points that
// would be walked (with `resume`, those without a finished run directory) and returns the script.
// Throws as runStudy does before it walks.
std::string writeStudySlurmScript(const StudyRequest& request, const std::vector<PreparedPoint>& points,
                                  const StudyBackend& backend, bool resume);

}  // namespace armswing::experiment
