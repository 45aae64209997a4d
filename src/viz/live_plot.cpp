#include "viz/live_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace armswing::viz {

LivePlot::LivePlot(const std::string& title, const std::vector<PlotLine>& lines, double window_s, double sample_dt_s,
                   double min_half_range, double max_half_range)
    : figure_(std::make_unique<mjvFigure>()),
      lines_(static_cast<int>(lines.size())),
      window_s_(window_s),
      sample_dt_s_(sample_dt_s),
      min_half_range_(min_half_range),
      max_half_range_(max_half_range),
      marker_t_(std::numeric_limits<double>::quiet_NaN()) {
  if (lines.empty() || lines.size() > kMaxLines) throw std::invalid_argument("LivePlot: 1 to 4 lines");
  capacity_ = static_cast<int>(std::ceil(window_s / sample_dt_s)) + 1;
  if (capacity_ > mjMAXLINEPNT) throw std::invalid_argument("LivePlot: window_s / sample_dt_s too large");
  mjvFigure& f = *figure_;
  mjv_defaultFigure(&f);
  std::snprintf(f.title, sizeof(f.title), "%s", title.c_str());
  std::snprintf(f.xlabel, sizeof(f.xlabel), "simulation time (s)");
  std::snprintf(f.xformat, sizeof(f.xformat), "%%.1f");
  std::snprintf(f.yformat, sizeof(f.yformat), "%%.3g");
  std::snprintf(f.minwidth, sizeof(f.minwidth), "-00.0");
  f.flg_legend = 1;
  f.flg_extend = 0;
  f.flg_ticklabel[0] = f.flg_ticklabel[1] = 1;
  f.gridsize[0] = 6;
  f.gridsize[1] = 5;
  f.linewidth = 2.0f;
  f.figurergba[0] = f.figurergba[1] = f.figurergba[2] = 0.08f;
  f.figurergba[3] = 1.0f;
  f.panergba[0] = f.panergba[1] = f.panergba[2] = 0.14f;
  f.panergba[3] = 1.0f;
  for (int i = 0; i < lines_; ++i) {
    std::snprintf(f.linename[i], sizeof(f.linename[i]), "%s", lines[i].name.c_str());
    for (int c = 0; c < 3; ++c) f.linergb[i][c] = lines[i].rgb[c];
  }
  clear();
}

LivePlot::~LivePlot() = default;

void LivePlot::clear() {
  for (int i = 0; i < mjMAXLINE; ++i) figure_->linepnt[i] = 0;
  has_points_ = false;
  marker_t_ = std::numeric_limits<double>::quiet_NaN();
}

void LivePlot::setMarker(double t_s) { marker_t_ = t_s; }

void LivePlot::push(double t_s, const double* values) {
  if (has_points_ && t_s < last_t_ + sample_dt_s_ - 1e-9) return;
  mjvFigure& f = *figure_;
  for (int i = 0; i < lines_; ++i) {
    float* data = f.linedata[i];
    int& n = f.linepnt[i];
    // Drop points that left the window (or make room): shift the rest to the front.
    int drop = 0;
    while (drop < n && (n - drop >= capacity_ || data[2 * drop] < t_s - window_s_)) ++drop;
    if (drop > 0) {
      std::memmove(data, data + 2 * drop, sizeof(float) * 2 * (n - drop));
      n -= drop;
    }
    data[2 * n] = static_cast<float>(t_s);
    const double v = std::isfinite(values[i]) ? values[i] : 0.0;
    data[2 * n + 1] = static_cast<float>(std::clamp(v, -max_half_range_, max_half_range_));
    ++n;
  }
  last_t_ = t_s;
  has_points_ = true;
}

void LivePlot::draw(const mjrRect& viewport, const mjrContext& context) {
  mjvFigure& f = *figure_;
  // x: the window ending now; y: symmetric about 0, wide enough for every point shown.
  const double t_end = has_points_ ? std::max(last_t_, window_s_) : window_s_;
  f.range[0][0] = static_cast<float>(t_end - window_s_);
  f.range[0][1] = static_cast<float>(t_end);
  double peak = min_half_range_;
  for (int i = 0; i < lines_; ++i) {
    for (int k = 0; k < f.linepnt[i]; ++k) peak = std::max(peak, std::abs(static_cast<double>(f.linedata[i][2 * k + 1])));
  }
  // Round the half-range up to 1, 2 or 5 × a power of ten, so the ticks read well.
  const double decade = std::pow(10.0, std::floor(std::log10(peak)));
  const double half = peak <= decade ? decade : peak <= 2 * decade ? 2 * decade : peak <= 5 * decade ? 5 * decade : 10 * decade;
  f.range[1][0] = static_cast<float>(-half);
  f.range[1][1] = static_cast<float>(half);
  const bool marker = std::isfinite(marker_t_) && marker_t_ >= f.range[0][0] && marker_t_ <= f.range[0][1];
  f.flg_selection = marker ? 1 : 0;
  f.selection = static_cast<float>(marker ? marker_t_ : 0.0);
  mjr_figure(viewport, &f, &context);
}

}  // namespace armswing::viz
