// Walking a study's points as a Slurm job array: write the array's files, submit them with
// sbatch, follow the array through squeue with progress, and read how each task ended (sacct, or
// scontrol where the cluster keeps no accounting).
#pragma once

#include <string>
#include <vector>

#include "experiment/batch.hpp"
#include "experiment/slurm_script.hpp"

namespace armswing::experiment {

// Writes DIR/slurm/array.sbatch and points.tsv (atomically) and makes DIR/slurm/logs/,
// DIR/slurm/status/ and DIR/logs/; returns the array (its script text is what was written).
// Throws std::invalid_argument as slurmArray does, std::runtime_error when a file cannot be written.
SlurmArray writeSlurmArray(const std::vector<BatchJob>& jobs, const std::string& study_dir, const SlurmOptions& options,
                           double timeout_s);

// Writes the array's files (emptying DIR/slurm/status/), submits them, and follows the array until
// it has left the queue, with progress on stderr when `progress`. Returns each job's end: its
// walk's exit status from DIR/slurm/status/<id>, or −1 and the reason (the task's Slurm state)
// where none came back. After SIGINT/SIGTERM it cancels the array (scancel) and returns what
// finished. Throws std::runtime_error with sbatch's message when the submission fails, and when
// squeue keeps failing for a minute (the array may still run: --resume collects it later).
std::vector<WalkEnd> runSlurmArray(const std::vector<BatchJob>& jobs, const std::string& study_dir,
                                   const SlurmOptions& options, double timeout_s, bool progress);

}  // namespace armswing::experiment
