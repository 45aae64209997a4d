#include "viz/replay.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "model/human_model.hpp"
#include "viz/display.hpp"
#include "viz/errors.hpp"
#include "viz/live_plot.hpp"
#include "viz/renderer.hpp"
#include "viz/scene_window.hpp"
#include "viz/snapshot_placement.hpp"

namespace armswing::viz {

namespace {

// Playback speeds the S key cycles through (replay seconds per wall second).
constexpr std::array<double, 5> kReplaySpeeds{1.0, 0.5, 0.25, 0.1, 2.0};
// Seconds of plot history, and the plot sampling interval, s.
constexpr double kReplayPlotWindow_s = 6.0, kReplayPlotSample_s = 0.01;
// Scrub steps: the arrow keys, and , / . (s).
constexpr double kScrubSmall_s = 0.1, kScrubLarge_s = 1.0;
// Frames per second at most.
constexpr double kReplayMaxFps = 60.0;

// The plotted columns of timeseries.csv, per row.
struct PlotRows {
  std::vector<double> time, moment, moment_pred, shoulder_l, shoulder_r;
};

// Reads the plotted columns: the stance foot's vertical moment (in double support the more
// loaded foot's) measured and predicted, and both shoulder flexions; InputError names a missing column.
PlotRows readPlotRows(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError("'" + path + "': cannot read");
  std::string line;
  std::getline(f, line);
  std::map<std::string, size_t> col;
  {
    std::stringstream h(line);
    std::string name;
    for (size_t i = 0; std::getline(h, name, ','); ++i) col[name] = i;
  }
  for (const char* need : {"time", "support", "moment_z_l", "moment_z_r", "moment_z_pred_l", "moment_z_pred_r",
                           "force_z_l", "force_z_r", "shoulder_flex_l", "shoulder_flex_r"}) {
    if (!col.count(need)) throw InputError("'" + path + "' has no column '" + need + "' (written by an older armswing?)");
  }
  PlotRows rows;
  std::vector<std::string> cells;
  while (std::getline(f, line)) {
    cells.clear();
    std::stringstream r(line);
    for (std::string cell; std::getline(r, cell, ',');) cells.push_back(cell);
    if (cells.size() < col.size()) continue;
    const auto num = [&](const char* name) { return std::strtod(cells[col[name]].c_str(), nullptr); };
    const std::string& support = cells[col["support"]];
    const bool left = support == "left" || (support == "double" && num("force_z_l") >= num("force_z_r"));
    rows.time.push_back(num("time"));
    rows.moment.push_back(num(left ? "moment_z_l" : "moment_z_r"));
    rows.moment_pred.push_back(num(left ? "moment_z_pred_l" : "moment_z_pred_r"));
    rows.shoulder_l.push_back(num("shoulder_flex_l"));
    rows.shoulder_r.push_back(num("shoulder_flex_r"));
  }
  return rows;
}

// Wall-clock seconds.
double wallNow() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// The replay window.
class Replayer {
 public:
  Replayer(const std::string& run_dir, const ViewerOptions& options);
  Replayer(const Replayer&) = delete;
  Replayer& operator=(const Replayer&) = delete;
  // The loop; returns the exit status.
  int run();

 private:
  // GLFW callbacks: keys are queued; the wheel zooms.
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onScroll(GLFWwindow* window, double dx, double dy);
  // Acts on one key.
  void handleKey(int key);
  // Moves the replay time to t (clamped to the run).
  void seek(double t);
  // Draws the pose at the replay time, the plots and the overlays.
  void draw();
  // Saves the window as `path`.
  void screenshot(const std::string& path);

  Run run_;
  ViewerOptions options_;
  PlotRows plot_rows_;
  std::string banner_;
  sim::DataPtr data_;
  int pelvis_body_ = -1;
  // The window and MuJoCo's drawing state.
  std::unique_ptr<SceneWindow> gl_;
  CameraView view_;
  std::string camera_name_ = "oblique";
  LivePlot moment_plot_, shoulder_plot_;
  std::vector<int> pending_keys_;
  // Replay time, s; paused; index into kReplaySpeeds; key help shown; quit asked.
  double t_ = 0.0;
  bool paused_ = false, show_help_ = true, quit_ = false;
  size_t speed_index_ = 0;
};

Replayer::Replayer(const std::string& run_dir, const ViewerOptions& options)
    : run_(loadRun(run_dir)),
      options_(options),
      plot_rows_(readPlotRows(run_dir + "/timeseries.csv")),
      banner_(endingBanner(run_dir, false)),
      moment_plot_("stance foot vertical moment m_z (N m)",
                   {{"measured", {1.0f, 0.55f, 0.1f}}, {"controller", {0.35f, 0.75f, 1.0f}}}, kReplayPlotWindow_s,
                   kReplayPlotSample_s, 1.0, 200.0),
      shoulder_plot_("shoulder flexion (deg, forward +)",
                     {{"left", {0.3f, 0.85f, 0.35f}}, {"right", {0.95f, 0.35f, 0.6f}}}, kReplayPlotWindow_s,
                     kReplayPlotSample_s, 5.0, 180.0) {
  data_.reset(mj_makeData(run_.model.get()));
  pelvis_body_ = mj_name2id(run_.model.get(), mjOBJ_BODY, model::names::kPelvis);
  view_ = cameraPreset(run_, camera_name_);
  t_ = run_.times.front();
  gl_ = std::make_unique<SceneWindow>(*run_.model, options_.width, options_.height, "armswing replay: " + run_dir, this,
                                      onKey, onScroll);
  for (int g = 0; g < mjNGROUP; ++g) gl_->option.sitegroup[g] = 0;
}

void Replayer::onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) static_cast<Replayer*>(glfwGetWindowUserPointer(window))->pending_keys_.push_back(key);
}

void Replayer::onScroll(GLFWwindow* window, double, double dy) {
  CameraView& v = static_cast<Replayer*>(glfwGetWindowUserPointer(window))->view_;
  v.distance_m = std::clamp(v.distance_m * std::pow(0.9, dy), 0.5, 20.0);
}

void Replayer::seek(double t) { t_ = std::clamp(t, run_.times.front(), run_.times.back()); }

void Replayer::handleKey(int key) {
  const std::vector<std::string>& cameras = cameraPresetNames();
  if (key >= GLFW_KEY_1 && key < GLFW_KEY_1 + static_cast<int>(cameras.size())) {
    camera_name_ = cameras[key - GLFW_KEY_1];
    view_ = cameraPreset(run_, camera_name_);
    return;
  }
  switch (key) {
    case GLFW_KEY_SPACE: paused_ = !paused_; break;
    case GLFW_KEY_S: speed_index_ = (speed_index_ + 1) % kReplaySpeeds.size(); break;
    case GLFW_KEY_RIGHT: seek(t_ + kScrubSmall_s); break;
    case GLFW_KEY_LEFT: seek(t_ - kScrubSmall_s); break;
    case GLFW_KEY_PERIOD: seek(t_ + kScrubLarge_s); break;
    case GLFW_KEY_COMMA: seek(t_ - kScrubLarge_s); break;
    case GLFW_KEY_HOME: case GLFW_KEY_R: seek(run_.times.front()); break;
    case GLFW_KEY_END: seek(run_.times.back()); break;
    case GLFW_KEY_H: case GLFW_KEY_F1: show_help_ = !show_help_; break;
    case GLFW_KEY_ESCAPE: case GLFW_KEY_Q: quit_ = true; break;
    default: break;
  }
}

void Replayer::draw() {
  const auto [width, height] = gl_->framebufferSize();
  const int plot_width = std::max(320, static_cast<int>(0.34 * width));
  const mjrRect scene_rect{0, 0, std::max(1, width - plot_width), height};
  mjr_setBuffer(mjFB_WINDOW, &gl_->context);
  mjr_rectangle(mjrRect{0, 0, width, height}, 0.1f, 0.1f, 0.12f, 1.0f);
  const size_t sample = run_.sampleAt(t_);
  mju_copy(data_->qpos, run_.qpos[sample].data(), run_.model->nq);
  mj_forward(run_.model.get(), data_.get());
  followPelvis(*run_.model, *data_, pelvis_body_, view_, gl_->camera);
  mjv_updateScene(run_.model.get(), data_.get(), &gl_->option, nullptr, &gl_->camera, mjCAT_ALL, &gl_->scene);
  mjr_render(scene_rect, &gl_->scene, &gl_->context);
  // The plots hold the window up to the replay time, refilled every frame so that scrubbing back works.
  moment_plot_.clear();
  shoulder_plot_.clear();
  const auto& tt = plot_rows_.time;
  for (size_t i = std::lower_bound(tt.begin(), tt.end(), t_ - kReplayPlotWindow_s) - tt.begin(); i < tt.size() && tt[i] <= t_; ++i) {
    const double m[2] = {plot_rows_.moment[i], plot_rows_.moment_pred[i]};
    const double s[2] = {plot_rows_.shoulder_l[i], plot_rows_.shoulder_r[i]};
    moment_plot_.push(tt[i], m);
    shoulder_plot_.push(tt[i], s);
  }
  moment_plot_.draw(mjrRect{scene_rect.width, height - height / 2, plot_width, height / 2}, gl_->context);
  shoulder_plot_.draw(mjrRect{scene_rect.width, 0, plot_width, height - height / 2}, gl_->context);
  const SupportPhase* phase = run_.phaseAt(run_.times[sample]);
  char right[256];
  std::snprintf(right, sizeof right, "%s\n%.2f / %.2f s\n%gx\n%d (%s)\n%s\n%s", conditionLabel(run_.config).c_str(),
                run_.times[sample], run_.times.back(), kReplaySpeeds[speed_index_], phase ? phase->step : 0,
                phase ? phase->support.c_str() : "", camera_name_.c_str(), paused_ ? "paused" : "playing");
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, scene_rect, "replay\ntime\nspeed\nstep\ncamera\nstate", right, &gl_->context);
  if (show_help_) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, scene_rect, "Space\nS\nLeft, Right\n, .\nHome, End\n1-5\nwheel\nH\nEsc",
                "pause / play\nspeed 1x 0.5x 0.25x 0.1x 2x\n-/+ 0.1 s\n-/+ 1 s\nstart, end\ncamera: oblique side front top follow\n"
                "zoom\nhide this help\nquit",
                &gl_->context);
  }
  if (!banner_.empty()) mjr_overlay(mjFONT_BIG, mjGRID_BOTTOMRIGHT, scene_rect, banner_.c_str(), nullptr, &gl_->context);
}

void Replayer::screenshot(const std::string& path) {
  const auto [width, height] = gl_->savePng(path);
  std::printf("%s: %dx%d at t = %.3f s of the replay\n", path.c_str(), width, height, t_);
  std::fflush(stdout);
}

int Replayer::run() {
  // Screenshots: jump to each time in turn, draw, save (no real-time wait).
  if (!options_.screenshots.empty()) {
    std::vector<ScreenshotRequest> shots = options_.screenshots;
    std::stable_sort(shots.begin(), shots.end(), [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
    for (const ScreenshotRequest& s : shots) {
      seek(s.at_s);
      glfwPollEvents();
      draw();
      screenshot(s.path);
      glfwSwapBuffers(gl_->window);
    }
    return 0;
  }
  const double start = wallNow();
  double last = start;
  while (!glfwWindowShouldClose(gl_->window) && !quit_) {
    const double now = wallNow();
    glfwPollEvents();
    for (size_t i = 0; i < pending_keys_.size(); ++i) handleKey(pending_keys_[i]);
    pending_keys_.clear();
    if (!paused_) seek(t_ + (now - last) * kReplaySpeeds[speed_index_]);
    last = now;
    draw();
    glfwSwapBuffers(gl_->window);
    if (options_.timeout_s > 0.0 && now - start >= options_.timeout_s) return 0;
    const double spare = 1.0 / kReplayMaxFps - (wallNow() - now);
    if (spare > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(spare));
  }
  return 0;
}

}  // namespace

std::string replayKeysHelp() {
  return "Replay keys:\n"
         "  Space        pause / play           S          speed 1x 0.5x 0.25x 0.1x 2x\n"
         "  Left, Right  -/+ 0.1 s              , .        -/+ 1 s\n"
         "  Home, End    start, end             1-5        camera: oblique side front top follow\n"
         "  wheel        zoom                   H, Esc     help, quit\n";
}

int runReplay(const std::string& run_dir, const ViewerOptions& options) {
  for (const ScreenshotRequest& s : options.screenshots) requireOutputPath(s.path);
  Replayer replayer(run_dir, options);
  return replayer.run();
}

}  // namespace armswing::viz
