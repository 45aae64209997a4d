#include "experiment/study_table.hpp"

#include <filesystem>
#include <sstream>

#include "experiment/batch.hpp"

namespace armswing::experiment {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

// Adds the numbers (and nulls) of `j` to `row` as prefix_<path>, depth first in `j`'s order.
void flatten(const nlohmann::json& j, const std::string& prefix, ordered_json& row) {
  if (!j.is_object()) {
    if (j.is_number() || j.is_null()) row[prefix] = j;
    return;
  }
  for (const auto& [k, v] : j.items()) flatten(v, prefix + "_" + k, row);
}

}  // namespace

ordered_json runMetrics(const std::string& run_dir, int exit_status) {
  ordered_json row;
  if (!fs::exists(fs::path(run_dir) / "summary.json")) {
    row["status"] = "error";
    row["exit_status"] = exit_status;
    return row;
  }
  const nlohmann::json s = readSummary(run_dir);
  const nlohmann::json& ss = s["steady_state"];
  row["status"] = s["status"];
  row["reason"] = s["reason"];
  row["fell"] = s["fell"];
  row["fall_time"] = s["fall_time"];
  row["steps_completed"] = s["steps_completed"];
  row["distance_m"] = s["distance"];
  row["steady_state_valid"] = ss["valid"];
  row["shoulder_range_left_deg"] = ss["shoulder_flex_range_deg"]["left"];
  row["shoulder_range_right_deg"] = ss["shoulder_flex_range_deg"]["right"];
  row["shoulder_stride_range_left_deg"] = ss["shoulder_flex_range_per_stride_deg"]["left"];
  row["shoulder_stride_range_right_deg"] = ss["shoulder_flex_range_per_stride_deg"]["right"];
  row["corr_shoulder_left_right"] = ss["corr_shoulder_left_right"];
  row["corr_shoulder_left_hip_right"] = ss["corr_shoulder_opposite_hip"]["left_vs_hip_right"];
  row["corr_shoulder_right_hip_left"] = ss["corr_shoulder_opposite_hip"]["right_vs_hip_left"];
  row["stance_moment_z_rms_Nm"] = ss["stance_moment_z_Nm"]["rms"];
  row["stance_moment_z_peak_Nm"] = ss["stance_moment_z_Nm"]["peak"];
  row["yaw_slip_max_deg"] = s["stance_yaw_slip_deg"]["max"];
  row["yaw_slip_total_deg"] = s["stance_yaw_slip_deg"]["total"];
  for (const auto& [k, v] : s["rms_error"].items()) row["rms_" + k] = v;
  row["joint_limit_ticks"] = s["joint_limit_ticks"];
  row["saturated_ticks"] = s["saturated_ticks"];
  row["moment_level_dropped_ticks"] = s["moment_level_dropped_ticks"];
  row["plan_cop_outside_support_max_m"] = s["plan"]["cop_outside_support_max_m"];
  return row;
}

ordered_json gaitMetrics(const nlohmann::json& summary) {
  ordered_json row = ordered_json::object();
  if (!summary.contains("steady_state")) return row;
  const nlohmann::json& ss = summary["steady_state"];
  for (const char* key : {"speed_m_s", "cadence_steps_per_min"}) {
    if (ss.contains(key)) row[key] = ss[key];
  }
  if (ss.contains("gait_cycle")) flatten(ss["gait_cycle"], "gait_cycle", row);
  if (ss.contains("yaw_budget")) flatten(ss["yaw_budget"], "yaw_budget", row);
  return row;
}

ordered_json armMetrics(const nlohmann::json& summary) {
  ordered_json row = ordered_json::object();
  if (!summary.contains("steady_state")) return row;
  const nlohmann::json& ss = summary["steady_state"];
  if (ss.contains("arms")) {
    for (const char* side : {"left", "right"}) {
      if (ss["arms"].contains(side)) flatten(ss["arms"][side], std::string("arms_") + side, row);
    }
    for (const char* k : {"stride_frequency_Hz", "fourier_strides"}) {
      if (ss["arms"].contains(k)) row[std::string("arms_") + k] = ss["arms"][k];
    }
  }
  if (ss.contains("free_moment_peak_Nm")) {
    for (const char* side : {"left", "right"}) row[std::string("free_moment_peak_") + side + "_Nm"] = ss["free_moment_peak_Nm"][side];
  }
  return row;
}

std::string toCsv(const ordered_json& rows) {
  const ordered_json* widest = nullptr;
  for (const auto& r : rows) {
    if (!widest || r.size() > widest->size()) widest = &r;
  }
  std::ostringstream out;
  if (!widest) return "";
  bool first = true;
  for (const auto& [k, v] : widest->items()) out << (first ? "" : ",") << k, first = false;
  out << "\n";
  for (const auto& r : rows) {
    first = true;
    for (const auto& [k, v] : widest->items()) {
      out << (first ? "" : ",");
      first = false;
      if (!r.contains(k) || r[k].is_null()) continue;
      out << csvField(r[k].is_string() ? r[k].get<std::string>() : r[k].dump());
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace armswing::experiment
