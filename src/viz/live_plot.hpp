// A scrolling time plot drawn by MuJoCo (mjvFigure + mjr_figure): the last `window_s` seconds of
// up to four named lines, sampled every `sample_dt_s`, x = simulation time (s), y in the plot's
// unit with a symmetric range between `min_half_range` and `max_half_range` (values beyond are
// drawn at the edge, so one wild sample, e.g. as the walk falls, does not flatten the rest).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace armswing::viz {

// One line's legend name and colour (RGB in [0, 1]).
struct PlotLine {
  // Legend text.
  std::string name;
  // Colour, RGB.
  std::array<float, 3> rgb{1.0f, 1.0f, 1.0f};
};

// A live plot of a few quantities against simulation time.
class LivePlot {
 public:
  // At most this many lines.
  static constexpr int kMaxLines = 4;

  // Title (with the unit), lines (1 to kMaxLines), the time shown (s), the sampling interval (s;
  // window_s / sample_dt_s must stay within mjMAXLINEPNT) and the smallest and largest y half-range.
  LivePlot(const std::string& title, const std::vector<PlotLine>& lines, double window_s, double sample_dt_s,
           double min_half_range, double max_half_range);
  ~LivePlot();
  LivePlot(const LivePlot&) = delete;
  LivePlot& operator=(const LivePlot&) = delete;

  // Adds the values (one per line, in the plot's unit) at simulation time t_s if a sample
  // interval has passed since the last point; drops points older than the window. Allocation-free.
  void push(double t_s, const double* values);
  // Forgets every point (a new walk).
  void clear();
  // Draws a vertical marker at time t_s (e.g. a mode switch) while it is inside the window; NaN: none.
  void setMarker(double t_s);
  // Draws the plot into `viewport` of the current buffer.
  void draw(const mjrRect& viewport, const mjrContext& context);

 private:
  std::unique_ptr<mjvFigure> figure_;
  int lines_ = 0, capacity_ = 0;
  double window_s_ = 0.0, sample_dt_s_ = 0.0, min_half_range_ = 0.0, max_half_range_ = 0.0, last_t_ = 0.0, marker_t_ = 0.0;
  bool has_points_ = false;
};

}  // namespace armswing::viz
