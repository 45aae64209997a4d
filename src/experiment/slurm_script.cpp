#include "experiment/slurm_script.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace armswing::experiment {

namespace {

// Throws when `text` cannot go into one field of points.tsv.
void checkField(const std::string& text, const std::string& id) {
  if (text.find_first_of("\t\n\r") == std::string::npos) return;
  throw std::invalid_argument("point " + id + ": the argument '" + text +
                              "' holds a tab or a line break, which the Slurm points file cannot carry");
}

// A number of seconds as sbatch and coreutils' timeout read it.
std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

}  // namespace

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char ch : text) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "'";
}

void checkSlurmArray(const std::vector<BatchJob>& jobs, const SlurmOptions& options) {
  for (const std::string& o : options.sbatch_options) {
    if (o.empty() || o[0] != '-' || o.find_first_of("\n\r") != std::string::npos) {
      throw std::invalid_argument("--sbatch '" + o + "': allowed: one sbatch option starting with '-', e.g. --partition=short");
    }
  }
  for (const BatchJob& job : jobs) {
    checkField(job.label, job.label);
    checkField(job.out_dir, job.label);
    for (const std::string& arg : job.args) checkField(arg, job.label);
  }
}

SlurmArray slurmArray(const std::vector<BatchJob>& jobs, const std::string& study_dir, const SlurmOptions& options,
                      double timeout_s, const std::string& armswing_exe, const std::string& work_dir) {
  checkSlurmArray(jobs, options);
  SlurmArray a;
  const int n = static_cast<int>(jobs.size());
  a.points_per_task = options.points_per_task > 0 ? options.points_per_task : std::max(1, (n + kMaxSlurmArrayTasks - 1) / kMaxSlurmArrayTasks);
  a.tasks = std::max(1, (n + a.points_per_task - 1) / a.points_per_task);
  for (const BatchJob& job : jobs) {
    a.points += job.label + "\t" + job.out_dir;
    for (const std::string& arg : job.args) a.points += "\t" + arg;
    a.points += "\n";
  }
  const std::string slurm_dir = study_dir + "/slurm";
  std::string s = "#!/bin/bash\n";
  s += "# armswing study: " + std::to_string(n) + " points as a job array of " + std::to_string(a.tasks) + " tasks of at most " +
       std::to_string(a.points_per_task) + (a.points_per_task == 1 ? " point" : " points") + ".\n";
  s += "# Written by `armswing study --backend slurm`, which submits it and collects the table. Each task\n"
       "# walks its lines of points.tsv (id, run directory, arguments of `armswing walk`) one after the\n"
       "# other into the study's layout and writes each walk's exit status to slurm/status/<id>. After\n"
       "# --dry-run: `sbatch` this file, then `armswing study ... --resume` collects the table.\n";
  s += "#SBATCH --job-name=armswing-study\n";
  s += "#SBATCH --array=0-" + std::to_string(a.tasks - 1) + (options.max_running > 0 ? "%" + std::to_string(options.max_running) : "") + "\n";
  s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  s += "#SBATCH --chdir=" + work_dir + "\n";
  s += "#SBATCH --output=" + slurm_dir + "/logs/task_%a.log\n";
  for (const std::string& o : options.sbatch_options) s += "#SBATCH " + o + "\n";
  s += "set -u\n";
  s += "armswing=" + shellQuote(armswing_exe) + "\n";
  s += "points_file=" + shellQuote(slurm_dir + "/points.tsv") + "\n";
  s += "status_dir=" + shellQuote(slurm_dir + "/status") + "\n";
  s += "log_dir=" + shellQuote(study_dir + "/logs") + "\n";
  s += "points_per_task=" + std::to_string(a.points_per_task) + "\n";
  s += timeout_s > 0 ? "limit=(timeout --kill-after=10 " + seconds(timeout_s) + ")\n" : "limit=()\n";
  s += "first=$((SLURM_ARRAY_TASK_ID * points_per_task + 1))\n";
  s += "last=$((first + points_per_task - 1))\n";
  s += "sed -n \"${first},${last}p\" \"$points_file\" | while IFS=$'\\t' read -r -a point; do\n";
  s += "  id=${point[0]}\n";
  s += "  \"${limit[@]}\" \"$armswing\" walk \"${point[@]:2}\" --out \"${point[1]}\" < /dev/null > \"$log_dir/$id.log\" 2>&1\n";
  s += "  echo $? > \"$status_dir/$id.partial\" && mv \"$status_dir/$id.partial\" \"$status_dir/$id\"\n";
  s += "done\n";
  a.script = s;
  return a;
}

}  // namespace armswing::experiment
