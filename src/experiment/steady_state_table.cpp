#include "experiment/steady_state_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace armswing::experiment {

namespace {

// `value` printed with `format`, or "n/a" when it is not finite.
std::string figure(double value, const char* format) {
  char text[32] = "n/a";
  if (std::isfinite(value)) std::snprintf(text, sizeof text, format, value);
  return text;
}

// One line of the ranges' table: three columns.
std::string tableRow(const char* name, const std::string& left, const std::string& right) {
  char line[96];
  std::snprintf(line, sizeof line, "    %-22s %8s %8s\n", name, left.c_str(), right.c_str());
  return line;
}

// One line of the ranges: name, left and right range, deg.
std::string rangeRow(const char* name, double left, double right) {
  return tableRow(name, figure(left, "%.1f"), figure(right, "%.1f"));
}

}  // namespace

std::string steadyStateTable(const ArmSwingMetrics& a, int steps) {
  if (!a.steady_valid) return "  steady state: none (" + a.steady_invalid_reason + ")\n";
  char line[256];
  std::snprintf(line, sizeof line, "  steady state (steps 3-%d): speed %s m/s, cadence %s steps/min\n", steps - 2,
                figure(a.speed, "%.3f").c_str(), figure(a.cadence, "%.1f").c_str());
  std::string out = line;
  out += tableRow("range, deg", "left", "right");
  out += rangeRow("shoulder flexion", a.shoulder_range_l, a.shoulder_range_r);
  out += rangeRow("shoulder abduction", a.angle_range[kShoulderAbdL], a.angle_range[kShoulderAbdR]);
  out += rangeRow("shoulder rotation", a.angle_range[kShoulderRotL], a.angle_range[kShoulderRotR]);
  out += rangeRow("elbow flexion", a.angle_range[kElbowFlexL], a.angle_range[kElbowFlexR]);
  std::snprintf(line, sizeof line,
                "    corr(L, R) of shoulder flexion %s; stance |m_z| in single support: RMS %s N·m, peak %s N·m\n"
                "    peak |m_z| of either foot over all phases, transfers included: %s N·m\n",
                figure(a.corr_shoulders, "%.2f").c_str(), figure(a.moment_z_rms, "%.2f").c_str(),
                figure(a.moment_z_peak, "%.2f").c_str(), figure(a.moment_z_peak_all_phases, "%.2f").c_str());
  out += line;
  const YawBudget& single = a.yaw_budget[0];
  if (single.ticks > 0) {
    std::snprintf(line, sizeof line,
                  "    dH_z/dt in single support: RMS %s N·m, of which the feet's free moments give %s %%, "
                  "the lever of their forces %s %%\n",
                  figure(single.rms_rate_Nm, "%.1f").c_str(), figure(100.0 * single.free_share, "%.0f").c_str(),
                  figure(100.0 * single.lever_share, "%.0f").c_str());
    out += line;
  }
  return out;
}

std::string gaitCycleLine(const GaitCycleMetrics& g) {
  if (g.stances == 0) return "";
  const auto span = [](const MeasureRange& r, double sign) {
    const double a = sign * r.min, b = sign * r.max;
    const std::string lo = figure(std::min(a, b), "%.0f"), hi = figure(std::max(a, b), "%.0f");
    return lo == hi ? lo : lo + "-" + hi;
  };
  char line[320];
  std::snprintf(line, sizeof line,
                "    gait: %d/%d stances heel -> flat -> toe; sole %s° toe-up at contact, %s° toe-down at toe-off;\n"
                "          stance knee %s° at mid single support; swing knee peak %s°\n",
                g.heel_flat_toe, g.stances, span(g.sole_pitch_at_contact_deg, 1.0).c_str(),
                span(g.sole_pitch_at_toe_off_deg, -1.0).c_str(), span(g.stance_knee_mid_single_support_deg, 1.0).c_str(),
                span(g.swing_knee_peak_deg, 1.0).c_str());
  return line;
}

}  // namespace armswing::experiment
