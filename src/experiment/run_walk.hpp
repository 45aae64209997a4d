// `armswing walk`: run one session to its end and write the run directory:
// timeseries.csv, summary.json, config.yaml. Written to a staging directory beside DIR and
// renamed into place at the end, so DIR never holds a half-written run.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "experiment/arm_swing_metrics.hpp"
#include "experiment/config.hpp"

namespace armswing::experiment {

// What summary.json holds.
struct RunSummary {
  // "finished", "fell" or "failed".
  std::string status;
  // Why it fell or failed.
  std::string reason;
  // True if the walk fell; time of the fall, s (or null in JSON).
  bool fell = false;
  double fall_time = 0.0;
  // Steps whose touchdown passed, of the planned number.
  int steps_completed = 0, steps_planned = 0;
  // Forward COM travel, measured and planned, m.
  double distance = 0.0, planned_distance = 0.0;
  // RMS task errors over the walk: COM (horizontal) and swing sole in m; orientations in deg.
  double rms_com = 0.0, rms_swing_foot = 0.0, rms_pelvis_ori = 0.0, rms_chest_ori = 0.0, rms_head_ori = 0.0;
  // Largest |τ| per joint, N·m, by joint name.
  std::map<std::string, double> peak_torque;
  // Ticks in which at least one torque hit its limit, or a joint pressed against its range.
  long saturated_ticks = 0, joint_limit_ticks = 0;
  // Largest whole-body CoP error (m) predicted by the last dry run of the plan (gait planning).
  double plan_cop_error = 0.0;
  // Simulated time and wall-clock time, s.
  double sim_time = 0.0, wall_time = 0.0;
  // Arm swing, stance moment and yaw slip (steady state; see arm_swing_metrics.hpp).
  ArmSwingMetrics arm_swing;
  // MuJoCo warnings raised during the run.
  std::vector<std::string> warnings;
};

// Runs the walk described by `config`, writing the run directory `out_dir` (created; an existing
// run directory there is replaced). `progress`: print a progress line to stderr.
RunSummary runWalk(const Config& config, const std::string& out_dir, bool progress);

// The summary as JSON text.
std::string toJson(const RunSummary& summary);

}  // namespace armswing::experiment
