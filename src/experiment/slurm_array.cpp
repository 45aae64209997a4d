#include "experiment/slurm_array.hpp"

#include <unistd.h>

#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "experiment/command.hpp"
#include "experiment/interrupt.hpp"
#include "experiment/walk_progress.hpp"

namespace armswing::experiment {

namespace fs = std::filesystem;

namespace {

// Seconds between two looks at the queue.
constexpr double kPollInterval_s = 2.0;
// Consecutive failed squeue calls (one per poll) after which the follower gives up.
constexpr int kMaxQueueFailures = 30;

// This executable's absolute path.
std::string thisExecutable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this executable's path (/proc/self/exe) for the Slurm script");
  return exe.string();
}

// Sleeps `seconds`, waking early on SIGINT/SIGTERM.
void interruptibleSleep(double seconds) {
  for (double t = 0; t < seconds && !interruptRequested(); t += 0.1) ::usleep(100000);
}

// The trimmed text of a file, "" when it is missing.
std::string readTrimmed(const fs::path& path) {
  std::ifstream f(path);
  std::string text;
  std::getline(f, text);
  return text;
}

// The array's tasks still in the queue, by state code (PD, R, CG, ...); `ended` when the queue no
// longer knows the job. Returns false when squeue failed for another reason.
bool queuedTasks(const std::string& job_id, std::map<std::string, int>& by_state, bool& ended) {
  const CommandOutput q = runCommand({"squeue", "-h", "-r", "-j", job_id, "-o", "%t"});
  by_state.clear();
  ended = false;
  if (q.exit_status != 0) {
    ended = q.text.find("Invalid job id") != std::string::npos;
    return ended;
  }
  std::istringstream lines(q.text);
  for (std::string state; std::getline(lines, state);) {
    if (!state.empty()) ++by_state[state];
  }
  ended = by_state.empty();
  return true;
}

// How each array task ended, by task index: sacct's State, or scontrol's JobState where the
// cluster keeps no accounting; empty when neither answers.
std::map<int, std::string> taskStates(const std::string& job_id) {
  std::map<int, std::string> states;
  const CommandOutput acct = runCommand({"sacct", "-n", "-X", "-P", "-j", job_id, "-o", "JobID,State"});
  if (acct.exit_status == 0) {
    std::istringstream lines(acct.text);
    for (std::string line; std::getline(lines, line);) {
      const size_t under = line.find('_'), bar = line.find('|');
      if (under == std::string::npos || bar == std::string::npos || under > bar) continue;
      try {
        states[std::stoi(line.substr(under + 1, bar - under - 1))] = line.substr(bar + 1, line.find(' ', bar) - bar - 1);
      } catch (const std::exception&) {
      }
    }
    if (!states.empty()) return states;
  }
  const CommandOutput show = runCommand({"scontrol", "-o", "show", "job", job_id});
  std::istringstream lines(show.text);
  for (std::string line; std::getline(lines, line);) {
    const auto field = [&](const std::string& key) {
      const size_t at = line.find(" " + key + "=");
      if (at == std::string::npos) return std::string();
      const size_t from = at + key.size() + 2;
      return line.substr(from, line.find(' ', from) - from);
    };
    try {
      states[std::stoi(field("ArrayTaskId"))] = field("JobState");
    } catch (const std::exception&) {
    }
  }
  return states;
}

// Counts the status files in `status_dir`.
std::size_t walksDone(const fs::path& status_dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(status_dir, ec)) n += entry.path().extension() != ".partial";
  return n;
}

// "3 queued, 2 running" from the queue's state codes.
std::string queueNote(const std::map<std::string, int>& by_state) {
  int queued = 0, running = 0;
  for (const auto& [state, n] : by_state) (state == "PD" ? queued : running) += n;
  return std::to_string(queued) + " tasks queued, " + std::to_string(running) + " running";
}

}  // namespace

SlurmArray writeSlurmArray(const std::vector<BatchJob>& jobs, const std::string& study_dir, const SlurmOptions& options,
                           double timeout_s) {
  const SlurmArray array = slurmArray(jobs, study_dir, options, timeout_s, thisExecutable(), fs::current_path().string());
  const fs::path slurm = fs::path(study_dir) / "slurm";
  for (const fs::path& d : {slurm / "logs", slurm / "status", fs::path(study_dir) / "logs"}) fs::create_directories(d);
  writeFileAtomically((slurm / "points.tsv").string(), array.points);
  writeFileAtomically((slurm / "array.sbatch").string(), array.script);
  return array;
}

std::vector<WalkEnd> runSlurmArray(const std::vector<BatchJob>& jobs, const std::string& study_dir,
                                   const SlurmOptions& options, double timeout_s, bool progress) {
  std::vector<WalkEnd> ends(jobs.size());
  if (jobs.empty()) return ends;
  const fs::path status_dir = fs::path(study_dir) / "slurm" / "status";
  fs::remove_all(status_dir);
  const SlurmArray array = writeSlurmArray(jobs, study_dir, options, timeout_s);
  const std::string script = (fs::path(study_dir) / "slurm" / "array.sbatch").string();
  const CommandOutput submit = runCommand({"sbatch", "--parsable", script});
  const std::string job_id = submit.text.substr(0, submit.text.find_first_of(";\n"));
  if (submit.exit_status != 0 || job_id.empty() || job_id.find_first_not_of("0123456789") != std::string::npos) {
    throw std::runtime_error("sbatch " + script + " failed" +
                             (submit.exit_status < 0 ? std::string(": sbatch not found (is Slurm's client installed?)")
                                                     : " (exit " + std::to_string(submit.exit_status) + "): " + submit.text));
  }
  if (progress) {
    std::fprintf(stderr, "  slurm: submitted array job %s: %d task%s of %d point%s at most (squeue -j %s)\n",
                 job_id.c_str(), array.tasks, array.tasks == 1 ? "" : "s", array.points_per_task,
                 array.points_per_task == 1 ? "" : "s", job_id.c_str());
  }
  WalkProgress bar(jobs.size());
  int failures = 0;
  bool cancelled = false;
  for (;;) {
    interruptibleSleep(kPollInterval_s);
    if (interruptRequested() && !cancelled) {
      runCommand({"scancel", job_id});
      cancelled = true;
    }
    std::map<std::string, int> by_state;
    bool ended = false;
    if (!queuedTasks(job_id, by_state, ended)) {
      if (++failures >= kMaxQueueFailures) {
        throw std::runtime_error("squeue has failed for " + std::to_string(static_cast<int>(kMaxQueueFailures * kPollInterval_s)) +
                                 " s; array job " + job_id + " may still be running: armswing study --resume collects it");
      }
      continue;
    }
    failures = 0;
    if (progress) bar.show(walksDone(status_dir), ended ? "" : queueNote(by_state));
    if (ended) break;
  }
  if (progress) bar.finish(walksDone(status_dir));
  const std::map<int, std::string> states = taskStates(job_id);
  for (size_t i = 0; i < jobs.size(); ++i) {
    const std::string status = readTrimmed(status_dir / jobs[i].label);
    try {
      if (!status.empty()) {
        ends[i].exit_status = std::stoi(status);
        continue;
      }
    } catch (const std::exception&) {
    }
    const int task = static_cast<int>(i) / array.points_per_task;
    const auto state = states.find(task);
    const std::string task_name = job_id + "_" + std::to_string(task);
    ends[i].reason = cancelled ? "not run: the study was interrupted and Slurm job " + job_id + " cancelled"
                               : "no exit status came back: Slurm task " + task_name + " ended " +
                                     (state == states.end() ? std::string("in a state Slurm no longer reports")
                                                            : state->second) +
                                     " before this walk finished (see slurm/logs/task_" + std::to_string(task) + ".log)";
  }
  return ends;
}

}  // namespace armswing::experiment
