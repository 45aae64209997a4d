#include "experiment/run_walk.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "experiment/interrupt.hpp"
#include "experiment/log_columns.hpp"
#include "experiment/gait_events.hpp"
#include "experiment/staged_dir.hpp"
#include "experiment/walk_session.hpp"

namespace armswing::experiment {

namespace fs = std::filesystem;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Sum of squares accumulated tick by tick, for RMS values.
struct Rms {
  double sum = 0.0;
  long count = 0;
  void add(double x) { sum += x * x, ++count; }
  double value() const { return count ? std::sqrt(sum / count) : 0.0; }
};

// The error for a file of the run directory that could not be written (errno says why).
std::runtime_error writeError(const std::string& file, const std::string& out_dir) {
  return std::runtime_error("cannot write " + file + " of run directory '" + out_dir + "': " + std::strerror(errno) +
                            "; nothing was written there (free disk space or choose another --out)");
}

// What a walk's ticks add up to: task-tracking RMS, peak torques, ticks in a range margin, and
// the tick counts of saturation, joint limits and a dropped moment level.
struct TickTally {
  explicit TickTally(int nu) : peak(nu, 0.0), margin_ticks(nu, 0) {}

  // Adds one tick.
  void add(const TickRecord& r, RunSummary& s) {
    const wbc::ControlResult& c = *r.control;
    const Eigen::VectorXd& e = c.task_error;
    com.add(comTaskError(e));
    const int stance = r.contacts.stanceFoot();
    if (stance >= 0) {
      swing.add(e[stance == 0 ? kTaskSwingPosR : kTaskSwingPosL]);
      swing_ori.add(e[stance == 0 ? kTaskSwingOriR : kTaskSwingOriL] * kRadToDeg);
    }
    pelvis_z.add(e[kTaskPelvisZ]);
    pelvis.add(e[kTaskPelvisOri] * kRadToDeg);
    chest.add(e[kTaskChestOri] * kRadToDeg);
    head.add(e[kTaskHeadOri] * kRadToDeg);
    for (size_t i = 0; i < peak.size(); ++i) {
      peak[i] = std::max(peak[i], std::abs(c.tau[i]));
      if (c.in_range_margin[i]) ++margin_ticks[i];
    }
    if (c.saturated > 0) ++s.saturated_ticks;
    if (r.joint_limits_active > 0) ++s.joint_limit_ticks;
    if (c.moment_level_dropped) ++s.moment_level_dropped_ticks;
    if (c.edge_friction_bound) ++s.edge_friction_ticks;
  }

  // Writes the totals into the summary.
  void finish(WalkSession& session, RunSummary& s) const {
    s.rms_com = com.value();
    s.rms_swing_foot = swing.value();
    s.rms_swing_ori = swing_ori.value();
    s.rms_pelvis_z = pelvis_z.value();
    s.rms_pelvis_ori = pelvis.value();
    s.rms_chest_ori = chest.value();
    s.rms_head_ori = head.value();
    const Eigen::VectorXd& margin = session.controller().rangeMargin();
    for (size_t i = 0; i < peak.size(); ++i) {
      const std::string& name = session.human().joints[i].name;
      s.peak_torque[name] = peak[i];
      if (margin[i] > 0.0) s.range_margin_ticks[name] = margin_ticks[i];
    }
  }

  std::vector<double> peak;
  std::vector<long> margin_ticks;
  Rms com, swing, swing_ori, pelvis_z, pelvis, chest, head;
};

// A one-line progress bar with an ETA on stderr, redrawn when the percentage changes.
class ProgressBar {
 public:
  // `end_s`: the simulated time at 100 %.
  explicit ProgressBar(double end_s) : end_s_(end_s), start_(std::chrono::steady_clock::now()) {}
  // Shows simulated time t (s).
  void show(double t) {
    const int percent = static_cast<int>(100.0 * t / end_s_);
    if (percent == last_percent_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = percent > 0 ? elapsed * (100 - percent) / percent : 0.0;
    const int filled = std::clamp(percent * 30 / 100, 0, 30);
    std::fprintf(stderr, "\r  walking [%s%s] t = %6.2f / %.2f s, ETA %.0f s ", std::string(filled, '#').c_str(),
                 std::string(30 - filled, '.').c_str(), t, end_s_, eta);
    last_percent_ = percent;
  }

 private:
  double end_s_;
  std::chrono::steady_clock::time_point start_;
  int last_percent_ = -1;
};

// Opens a log file in the staging directory; throws the write error naming out_dir.
std::FILE* openLog(const fs::path& staging, const char* name, const std::string& out_dir) {
  std::FILE* f = std::fopen((staging / name).c_str(), "w");
  if (!f) throw writeError(name, out_dir);
  return f;
}

// The headers of qpos.csv (the root's 7 coordinates, then every joint by name) and of
// torques.csv (every actuator by name).
void writeReplayHeaders(const mjModel* m, std::FILE* qcsv, std::FILE* tcsv) {
  std::fputs("time,root_x,root_y,root_z,root_qw,root_qx,root_qy,root_qz", qcsv);
  for (int j = 1; j < m->njnt; ++j) std::fprintf(qcsv, ",%s", mj_id2name(m, mjOBJ_JOINT, j));
  std::fputs("\n", qcsv);
  std::fputs("time", tcsv);
  for (int a = 0; a < m->nu; ++a) std::fprintf(tcsv, ",%s", mj_id2name(m, mjOBJ_ACTUATOR, a));
  std::fputs("\n", tcsv);
}

// Walks the session to its end, writing timeseries.csv, qpos.csv, torques.csv and events.csv
// into `staging` and the measures into `s` (all but the plan's, which the caller sets, and the
// wall time).
void walk(WalkSession& session, const fs::path& staging, const std::string& out_dir, bool progress, long log_every,
          ArmSwingAccumulator& arm_swing, RunSummary& s) {
  std::FILE* csv = openLog(staging, "timeseries.csv", out_dir);
  writeLogHeader(csv);
  // qpos.csv: the full configuration at the same instants, for replay and rendering; torques.csv:
  // every actuator's torque at those instants.
  std::FILE *qcsv = nullptr, *tcsv = nullptr;
  try {
    qcsv = openLog(staging, "qpos.csv", out_dir);
    tcsv = openLog(staging, "torques.csv", out_dir);
  } catch (...) {
    std::fclose(csv);
    if (qcsv) std::fclose(qcsv);
    throw;
  }
  const mjModel* m = session.world().model();
  writeReplayHeaders(m, qcsv, tcsv);
  GaitEventDetector events(kStanceForceMin_N);
  GaitCycleTally cycles(session.plan().params().steps);
  TickTally tally(m->nu);
  ProgressBar bar(session.endTime());
  long ticks = 0;
  // The rows' text, built in one buffer and written with one call each.
  CsvRow row;
  SessionStatus st = SessionStatus::Running;
  while (st == SessionStatus::Running) {
    if (interruptRequested()) {
      std::fclose(csv), std::fclose(qcsv), std::fclose(tcsv);
      throw Interrupted();
    }
    st = session.tick();
    if (st == SessionStatus::Failed) break;
    const TickRecord& r = session.record();
    tally.add(r, s);
    arm_swing.add(r);
    cycles.add(r);
    events.add(r.time, r.step_index, {r.wrench_meas[0].f_W.z(), r.wrench_meas[1].f_W.z()});
    if (ticks % log_every == 0) {
      writeLogRow(csv, r, row);
      const mjtNum* q = session.robot().data()->qpos;
      row.clear();
      row.number(r.time, 4);
      for (int i = 0; i < m->nq; ++i) row.number(q[i], 7);
      row.write(qcsv);
      row.clear();
      row.number(r.time, 4);
      for (int i = 0; i < r.control->tau.size(); ++i) row.number(r.control->tau[i], 3);
      row.write(tcsv);
    }
    ++ticks;
    if (progress) bar.show(r.time);
  }
  if (progress) std::fprintf(stderr, "\n");
  const bool csv_ok = std::fclose(csv) == 0, qcsv_ok = std::fclose(qcsv) == 0, tcsv_ok = std::fclose(tcsv) == 0;
  if (!csv_ok) throw writeError("timeseries.csv", out_dir);
  if (!qcsv_ok) throw writeError("qpos.csv", out_dir);
  if (!tcsv_ok) throw writeError("torques.csv", out_dir);
  if (!writeGaitEvents((staging / "events.csv").string(), events.events())) throw writeError("events.csv", out_dir);

  s.status = st == SessionStatus::Finished ? "finished" : st == SessionStatus::Fell ? "fell" : "failed";
  s.reason = session.reason();
  s.fell = st == SessionStatus::Fell;
  s.sim_time = session.simTime();
  s.fall_time = s.sim_time;
  s.steps_completed = session.stepsCompleted();
  s.distance = session.robot().p_W_com().x() - session.comStart().x();
  s.arm_swing = arm_swing.result(s.status + (s.reason.empty() ? "" : ": " + s.reason));
  s.gait_cycle = cycles.result();
  tally.finish(session, s);
  s.warnings = sim::takeMujocoWarnings();
}

// One extent of the body angles as JSON, {knee_flex: {left, right}, …, pelvis_yaw: value, …}, deg;
// null where there is no valid value.
nlohmann::ordered_json angleJson(const BodyAngles& deg) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  const auto& names = bodyAngleNames();
  for (int k = 0; k < kBodyAngleCount; ++k) {
    const nlohmann::ordered_json v = std::isfinite(deg[k]) ? nlohmann::ordered_json(deg[k]) : nullptr;
    if (names[k].side < 0) {
      j[names[k].joint] = v;
    } else {
      j[names[k].joint][names[k].side == 0 ? "left" : "right"] = v;
    }
  }
  return j;
}

// A measure as JSON: null when it is NaN or infinite (no valid value).
nlohmann::ordered_json measure(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nullptr; }

// summary.json's steady_state.gait_cycle.
nlohmann::ordered_json gaitCycleJson(const GaitCycleMetrics& g) {
  const auto range = [](const MeasureRange& r) {
    return nlohmann::ordered_json{{"min", measure(r.min)}, {"max", measure(r.max)}};
  };
  return {{"stances", g.stances},
          {"heel_flat_toe", g.heel_flat_toe},
          {"sole_pitch_at_contact_deg", range(g.sole_pitch_at_contact_deg)},
          {"sole_pitch_at_toe_off_deg", range(g.sole_pitch_at_toe_off_deg)},
          {"stance_knee_mid_single_support_deg", range(g.stance_knee_mid_single_support_deg)},
          {"swings", g.swings},
          {"swing_knee_peak_deg", range(g.swing_knee_peak_deg)}};
}

// An extent as JSON: {min, max, range}, deg.
nlohmann::ordered_json extentJson(double lo, double hi, double range) {
  return {{"min", measure(lo)}, {"max", measure(hi)}, {"range", measure(range)}};
}

// The arms' steady-state measures, set beside people's (human_compare.hpp): per arm the extent of
// shoulder flexion, abduction and rotation and of elbow flexion (the same numbers as
// shoulder_flex_range_deg and joint_*_deg), shoulder flexion's stride- and step-frequency
// amplitudes and their ratio, and the correlation with the opposite hip.
nlohmann::ordered_json armsJson(const ArmSwingMetrics& a) {
  nlohmann::ordered_json j;
  const std::array<double, 2> shoulder_range = {a.shoulder_range_l, a.shoulder_range_r};
  const std::array<double, 2> corr_opposite_hip = {a.corr_shoulder_l_hip_r, a.corr_shoulder_r_hip_l};
  for (int f = 0; f < 2; ++f) {
    nlohmann::ordered_json arm;
    arm["shoulder_flex_deg"] = extentJson(a.shoulder_min[f], a.shoulder_max[f], shoulder_range[f]);
    for (const auto& [key, angle] : {std::pair{"shoulder_abd_deg", kShoulderAbdL}, std::pair{"shoulder_rot_deg", kShoulderRotL},
                                     std::pair{"elbow_flex_deg", kElbowFlexL}}) {
      arm[key] = extentJson(a.angle_min[angle + f], a.angle_max[angle + f], a.angle_range[angle + f]);
    }
    arm["shoulder_flex_amplitude_deg"] = {{"stride", measure(a.shoulder_stride_amp[f])},
                                          {"step", measure(a.shoulder_step_amp[f])},
                                          {"stride_to_step", measure(a.shoulder_stride_amp[f] / a.shoulder_step_amp[f])}};
    arm["corr_opposite_hip"] = measure(corr_opposite_hip[f]);
    j[f == 0 ? "left" : "right"] = arm;
  }
  j["stride_frequency_Hz"] = measure(a.stride_frequency_Hz);
  j["fourier_strides"] = a.fourier_strides;
  return j;
}

// The vertical angular-momentum budget's steady-state figures (angular_momentum.hpp), N·m·s.
nlohmann::ordered_json momentumJson(const AngularMomentumBudget& b) {
  return {{"rms_Nms",
           {{"total", measure(b.rms_total)},
            {"legs", measure(b.rms_group[kGroupLegs])},
            {"arms", measure(b.rms_group[kGroupArms])},
            {"trunk", measure(b.rms_group[kGroupTrunk])},
            {"sum_abs_groups", measure(b.rms_abs_groups)},
            {"sum_abs_segments", measure(b.rms_abs_segments)}}},
          {"cancellation", measure(b.cancellation)},
          {"cancellation_groups", measure(b.cancellation_groups)},
          {"samples", b.samples}};
}

// Where the vertical angular momentum's rate comes from, per support kind (yaw_budget.hpp), N·m.
nlohmann::ordered_json yawBudgetJson(const YawBudgetBySupport& budget) {
  nlohmann::ordered_json j;
  for (int k = 0; k < 2; ++k) {
    const YawBudget& b = budget[k];
    j[k == 0 ? "single_support" : "double_support"] = {{"rms_rate_Nm", measure(b.rms_rate_Nm)},
                                                       {"rms_free_Nm", measure(b.rms_free_Nm)},
                                                       {"rms_lever_Nm", measure(b.rms_lever_Nm)},
                                                       {"rms_residual_Nm", measure(b.rms_residual_Nm)},
                                                       {"free_share", measure(b.free_share)},
                                                       {"lever_share", measure(b.lever_share)},
                                                       {"ticks", b.ticks}};
  }
  return j;
}

}  // namespace

std::string toJson(const RunSummary& s) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["status"] = s.status;
  j["reason"] = s.reason;
  j["fell"] = s.fell;
  j["fall_time"] = s.fell ? ordered_json(s.fall_time) : ordered_json(nullptr);
  j["steps_completed"] = s.steps_completed;
  j["steps_planned"] = s.steps_planned;
  j["distance"] = s.distance;
  j["planned_distance"] = s.planned_distance;
  j["rms_error"] = {{"com_m", s.rms_com},
                    {"swing_foot_m", s.rms_swing_foot},
                    {"swing_ori_deg", s.rms_swing_ori},
                    {"pelvis_z_m", s.rms_pelvis_z},
                    {"pelvis_ori_deg", s.rms_pelvis_ori},
                    {"chest_ori_deg", s.rms_chest_ori},
                    {"head_ori_deg", s.rms_head_ori}};
  j["peak_torque_Nm"] = s.peak_torque;
  j["saturated_ticks"] = s.saturated_ticks;
  j["joint_limit_ticks"] = s.joint_limit_ticks;
  j["moment_level_dropped_ticks"] = s.moment_level_dropped_ticks;
  j["edge_friction_ticks"] = s.edge_friction_ticks;
  j["range_margin_ticks"] = s.range_margin_ticks;
  j["plan"] = {{"cop_error_max_m", measure(s.plan_cop_error)},
               {"cop_outside_support_max_m", s.plan_cop_outside},
               {"cop_outside_tolerance_m", kPlanCopTolerance},
               {"dry_run_failure", s.plan_failure},
               {"infeasible", s.plan_infeasible},
               {"walked_with_force", s.plan_forced},
               {"from_cache", s.plan_from_cache}};
  j["sim_time"] = s.sim_time;
  j["wall_time"] = s.wall_time;
  const ArmSwingMetrics& a = s.arm_swing;
  j["steady_state"] = {
      {"valid", a.steady_valid},
      {"reason", a.steady_invalid_reason},
      {"samples", a.samples},
      {"speed_m_s", measure(a.speed)},
      {"cadence_steps_per_min", measure(a.cadence)},
      {"shoulder_flex_range_deg", {{"left", measure(a.shoulder_range_l)}, {"right", measure(a.shoulder_range_r)}}},
      {"shoulder_flex_range_per_stride_deg",
       {{"left", measure(a.shoulder_stride_range_l)}, {"right", measure(a.shoulder_stride_range_r)},
        {"strides", a.strides}}},
      {"corr_shoulder_left_right", measure(a.corr_shoulders)},
      {"corr_shoulder_opposite_hip",
       {{"left_vs_hip_right", measure(a.corr_shoulder_l_hip_r)}, {"right_vs_hip_left", measure(a.corr_shoulder_r_hip_l)}}},
      {"corr_shoulder_same_hip",
       {{"left_vs_hip_left", measure(a.corr_shoulder_l_hip_l)}, {"right_vs_hip_right", measure(a.corr_shoulder_r_hip_r)}}},
      {"stance_moment_z_Nm",
       {{"rms", measure(a.moment_z_rms)}, {"peak", measure(a.moment_z_peak)}, {"rms_predicted", measure(a.moment_z_pred_rms)},
         {"peak_all_phases", measure(a.moment_z_peak_all_phases)}}}};
  j["steady_state"]["joint_range_deg"] = angleJson(a.angle_range);
  j["steady_state"]["joint_min_deg"] = angleJson(a.angle_min);
  j["steady_state"]["joint_max_deg"] = angleJson(a.angle_max);
  j["steady_state"]["arms"] = armsJson(a);
  j["steady_state"]["free_moment_peak_Nm"] = {{"left", measure(a.free_moment_peak[0])},
                                             {"right", measure(a.free_moment_peak[1])},
                                             {"stance_force_min_N", kStanceForceMin_N}};
  j["steady_state"]["angular_momentum_z"] = momentumJson(a.momentum);
  j["steady_state"]["yaw_budget"] = yawBudgetJson(a.yaw_budget);
  j["steady_state"]["gait_cycle"] = gaitCycleJson(s.gait_cycle);
  j["stance_yaw_slip_deg"] = {{"max", a.yaw_slip_max}, {"total", a.yaw_slip_total}};
  j["mujoco_warnings"] = s.warnings;
  return j.dump(2) + "\n";
}

RunSummary runWalk(const Config& config, const std::string& out_dir, bool progress, bool force,
                   const std::string& plan_cache_dir) {
  const auto wall_start = std::chrono::steady_clock::now();
  sim::takeMujocoWarnings();
  WalkSession session(config, plan_cache_dir);
  const std::string infeasible = session.planInfeasibility();
  const fs::path staging = makeStaging(out_dir);
  RunSummary s;
  s.steps_planned = config.gait.steps;
  s.planned_distance = session.plan().plannedDistance();
  s.plan_cop_error = session.planCheck().cop_error_max_m;
  s.plan_cop_outside = session.planCheck().cop_outside_max_m;
  s.plan_failure = session.planCheck().failure;
  s.plan_from_cache = session.planFromCache();
  s.plan_infeasible = infeasible;
  const int nu = session.world().model()->nu;
  for (int i = 0; i < nu; ++i) {
    s.peak_torque[session.human().joints[i].name] = 0.0;
    if (session.controller().rangeMargin()[i] > 0.0) s.range_margin_ticks[session.human().joints[i].name] = 0;
  }
  // One log row (and one arm-swing sample) every 10 ms.
  const long log_every = std::max(1L, std::lround(0.01 / config.sim.timestep));
  ArmSwingAccumulator arm_swing(config.gait.steps, log_every);
  try {
    {
      std::ofstream cfg(staging / "config.yaml");
      cfg << toYaml(config);
      if (!cfg) throw writeError("config.yaml", out_dir);
    }
    if (!infeasible.empty() && !force) {
      // Not walked: the run directory records why (no time series).
      s.status = "infeasible";
      s.reason = infeasible;
      s.arm_swing = arm_swing.result("the walk was not started");
      s.arm_swing.steady_invalid_reason = "the walk was not started: its plan is infeasible";
    } else {
      walk(session, staging, out_dir, progress, log_every, arm_swing, s);
      s.plan_forced = !infeasible.empty();
    }
    s.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    {
      std::ofstream js(staging / "summary.json");
      js << toJson(s);
      js.flush();
      if (!js) throw writeError("summary.json", out_dir);
    }
    publish(staging, out_dir, "summary.json", "an armswing run directory");
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }
  return s;
}

}  // namespace armswing::experiment
