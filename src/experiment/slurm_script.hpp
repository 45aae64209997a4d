// The Slurm job array of a study (`armswing study --backend slurm`): DIR/slurm/array.sbatch and
// DIR/slurm/points.tsv. Each array task walks a chunk of the points one after the other with
// `armswing walk`, into the layout the local backend writes (the same run directories and logs),
// and records each walk's exit status in DIR/slurm/status/<id>.
#pragma once

#include <string>
#include <vector>

#include "experiment/batch.hpp"

namespace armswing::experiment {

// How the array is cut and submitted.
struct SlurmOptions {
  // Points one array task walks one after the other (0: the fewest that keep the array at
  // kMaxSlurmArrayTasks tasks or fewer).
  int points_per_task = 0;
  // Array tasks running at once (sbatch's %N throttle; 0: as many as the cluster gives).
  int max_running = 0;
  // Further sbatch options, one #SBATCH line each (e.g. "--partition=short", "--time=00:10:00").
  std::vector<std::string> sbatch_options;
};

// Array tasks at most when points_per_task is left to armswing (Slurm's default MaxArraySize is 1001).
constexpr int kMaxSlurmArrayTasks = 1000;

// The array's files as text, and how the points were cut.
struct SlurmArray {
  // DIR/slurm/array.sbatch.
  std::string script;
  // DIR/slurm/points.tsv: one line per point: id, run directory, then the walk's arguments, tab-separated.
  std::string points;
  // Number of array tasks and points per task.
  int tasks = 0, points_per_task = 0;
};

// The files for walking `jobs` (each job's label is its point id, out_dir its run directory) from
// `work_dir` (the sbatch --chdir; relative paths in the jobs and `study_dir` are relative to it)
// with the executable `armswing_exe` (absolute; nodes must see it and the study directory at the
// same paths). A walk past `timeout_s` s (0: no limit) is stopped by coreutils' timeout (status
// 124). Throws as checkSlurmArray does.
SlurmArray slurmArray(const std::vector<BatchJob>& jobs, const std::string& study_dir, const SlurmOptions& options,
                      double timeout_s, const std::string& armswing_exe, const std::string& work_dir);

// Throws std::invalid_argument naming the option or point when an sbatch option does not start
// with '-' or holds a line break, or a job's label, run directory or argument holds a tab or a
// line break (points.tsv cannot carry them).
void checkSlurmArray(const std::vector<BatchJob>& jobs, const SlurmOptions& options);

// `text` quoted for bash (single quotes, an embedded ' as '\'').
std::string shellQuote(const std::string& text);

}  // namespace armswing::experiment
