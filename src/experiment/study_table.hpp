// The tables of the studies (reproduce, sweep, study): one row of steady-state measures per run
// directory, and rows written as CSV.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace armswing::experiment {

// The measures of one run directory, flat, in a fixed order (sweep's columns): status, reason,
// fall, distance, steady-state arm swing, stance moment, yaw slip, RMS errors, tick counts. Without
// a summary.json: {status: "error", exit_status}.
nlohmann::ordered_json runMetrics(const std::string& run_dir, int exit_status);

// The gait's steady-state speed_m_s and cadence_steps_per_min, its gait cycle
// (steady_state.gait_cycle flattened to gait_cycle_<...>) and its yaw budget (steady_state.yaw_budget
// to yaw_budget_<...>) (null where there is none, absent for older summaries that lack them).
nlohmann::ordered_json gaitMetrics(const nlohmann::json& summary);

// The arms' steady-state measures of a summary (steady_state.arms flattened to arms_<side>_<...>,
// and free_moment_peak_Nm's left and right), null where there is none; empty for older summaries
// that lack them.
nlohmann::ordered_json armMetrics(const nlohmann::json& summary);

// Rows as CSV: the columns of the row with the most keys (the first such), one line per row, empty
// fields for null or missing values, fields quoted when they hold a comma, a quote or a line break.
std::string toCsv(const nlohmann::ordered_json& rows);

}  // namespace armswing::experiment
