// `armswing study` on the local backend: every point of grids × samples walked (on the local
// cores, as child processes) into DIR/points/<id>/, one table DIR/study.csv and study.json of
// their steady-state measures, DIR/study_timing.json with the wall times; --resume walks only
// the points that have no finished run directory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

// Walks the points `parallel` at a time (with `resume`, only those without a finished run
// directory whose config.yaml equals the point's), then writes study.csv, study.json and
// study_timing.json atomically. A point that falls, fails or whose walk crashes is a row with its
// status and reason. Throws std::invalid_argument when out_dir holds something that is not a study
// (before writing), std::runtime_error when an output cannot be written, Interrupted after
// SIGINT/SIGTERM (the table then lists unwalked points as "not_run").
StudyOutcome runStudy(const StudyRequest& request, const std::vector<PreparedPoint>& points, int parallel, bool resume,
                      bool progress);

}  // namespace armswing::experiment
