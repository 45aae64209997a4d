#include "viz/viewer.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>
#include <thread>

#include "experiment/foot_moment_policy.hpp"
#include "experiment/walk_session.hpp"
#include "viz/display.hpp"
#include "viz/errors.hpp"
#include "viz/live_plot.hpp"
#include "viz/realtime_pacer.hpp"
#include "viz/renderer.hpp"
#include "viz/scene_window.hpp"

namespace armswing::viz {

namespace {

using experiment::FootMomentMode;
using experiment::SessionStatus;
using experiment::WalkSession;

// Playback speeds the S key cycles through, simulation s per wall s.
constexpr std::array<double, 4> kSpeeds{1.0, 0.5, 0.25, 0.1};
// Frames per second the loop is held to when the display does not (no vsync, e.g. Xvfb).
constexpr double kMaxFps = 60.0;
// Wall-clock time one frame may spend simulating, s: at least the minimum, else twice what drawing
// the last frame took (software OpenGL draws slowly), at most the maximum; beyond it the walk
// runs slower than asked.
constexpr double kStepBudgetMin_s = 0.025, kStepBudgetMax_s = 0.15;
// The most wall-clock time one frame catches up, s.
constexpr double kMaxCatchUp_s = 0.25;
// Shown in the plots: this many seconds of simulation, a point every 10 ms.
constexpr double kPlotWindow_s = 6.0, kPlotSample_s = 0.01;
// Share of the window's width the plot column takes.
constexpr double kPlotColumnShare = 0.34;
// A switch from free to zero while walking ramps the |m_z| bound from kZeroRampFrom_Nm (above the
// free walk's peaks) down to 0 over kZeroRamp_s: held at zero at once, the arms (at rest) must
// take the whole yaw moment in one go and the walk falls within a step; ramped, the swing builds up.
constexpr double kZeroRampFrom_Nm = 25.0, kZeroRamp_s = 2.0;
// Radians to degrees.
constexpr double kRadToDeg = 180.0 / M_PI;

// Key names keyFromName knows, and their GLFW codes.
struct NamedKey {
  const char* name;
  int code;
};
constexpr std::array<NamedKey, 3> kNamedKeys{{{"space", GLFW_KEY_SPACE}, {"esc", GLFW_KEY_ESCAPE}, {"escape", GLFW_KEY_ESCAPE}}};

// Seconds on a monotonic clock.
double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A status as the overlay and the log say it.
const char* statusName(SessionStatus s) {
  switch (s) {
    case SessionStatus::Running: return "running";
    case SessionStatus::Finished: return "finished";
    case SessionStatus::Fell: return "fell";
    case SessionStatus::Failed: return "failed";
  }
  return "?";
}

// The foot-moment mode with what it means, for the overlay.
std::string modeText(const experiment::Config& c) {
  switch (c.control.foot_moment) {
    case FootMomentMode::Free: return "FREE (stance m_z unconstrained)";
    case FootMomentMode::Zero: return "ZERO (stance m_z held at 0)";
    case FootMomentMode::Limit: {
      char text[64];
      std::snprintf(text, sizeof(text), "LIMIT (|stance m_z| <= %.3g N m)", c.control.foot_moment_limit);
      return text;
    }
    case FootMomentMode::Share: {
      char text[64];
      std::snprintf(text, sizeof(text), "SHARE (stance keeps %.0f %% of m_z)", 100.0 * c.control.foot_moment_share);
      return text;
    }
  }
  return "?";
}

// The |m_z| bound (N m) of a free-to-zero ramp begun at t0_s, at t_s; 0 once it has run out.
double rampBound(double t0_s, double t_s) { return std::max(0.0, kZeroRampFrom_Nm * (1.0 - (t_s - t0_s) / kZeroRamp_s)); }

// The window, the renderer and the walk; one per runViewer.
class Viewer {
 public:
  Viewer(const experiment::Config& config, const ViewerOptions& options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // The render loop; returns the exit status.
  int run();

 private:
  // GLFW callbacks: keys are queued and acted on in the loop; the wheel zooms.
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onScroll(GLFWwindow* window, double dx, double dy);

  // Starts planning a walk of config_ on a worker thread (the old walk stays on screen).
  void startPlanning();
  // Takes the planned walk once it is ready; rethrows the planner's exception.
  void collectPlanned();
  // Acts on one key.
  void handleKey(int key);
  // Mouse drag: rotates the camera.
  void handleMouse();
  // Sets the controller's policy for config_'s mode and the ramp, at simulation time t_s; ends a ramp that ran out.
  void applyPolicy(double t_s);
  // Simulates the ticks the wall clock owes (at most up to the next screenshot time).
  void advance(double wall_dt_s);
  // Draws the scene, the plots and the overlays into the back buffer.
  void draw();
  // Draws the banner over the scene (`scene_rect`, window `height` px): planning, or how the walk ended.
  void drawBanner(const mjrRect& scene_rect, int height, SessionStatus status);
  // Saves the screenshots that are due; true when none is left to take.
  bool takeDueScreenshots();
  // Simulation time of the walk on screen, s (0 before the first).
  double simTime() const;
  // The earliest screenshot time not yet reached, s (infinity when none).
  double nextScreenshotTime() const;

  experiment::Config config_;
  ViewerOptions options_;
  sim::ModelPtr model_;
  sim::DataPtr data_;
  int pelvis_body_ = -1;
  // The window and MuJoCo's drawing state (after model_, which it draws).
  std::unique_ptr<SceneWindow> gl_;
  CameraView view_, default_view_;
  std::unique_ptr<WalkSession> session_;
  std::future<std::unique_ptr<WalkSession>> planning_;
  double planning_started_ = 0.0;
  // Simulation time a free-to-zero ramp began, s; NaN when none is running.
  double ramp_t0_ = NAN;
  LivePlot moment_plot_, shoulder_plot_;
  RealTimePacer pacer_;
  std::vector<int> pending_keys_;
  std::vector<bool> screenshot_taken_;
  std::vector<bool> key_fired_;
  bool paused_ = false, show_help_ = true, reported_end_ = false;
  size_t speed_index_ = 0;
  // Measured playback rate (simulation s per wall s) and the clocks it is measured from.
  double rate_ = 0.0, rate_wall_mark_ = 0.0, rate_sim_mark_ = 0.0;
  // Frames drawn per wall second (measured with the rate), frames since the mark, and the wall
  // time the last frame's drawing took, s.
  double fps_ = 0.0, draw_s_ = 0.0;
  int frames_since_mark_ = 0;
  // Mouse drag state: dragging, and the last cursor position (screen pixels).
  bool dragging_ = false;
  double cursor_x_ = 0.0, cursor_y_ = 0.0;
};

Viewer::Viewer(const experiment::Config& config, const ViewerOptions& options)
    : config_(config),
      options_(options),
      moment_plot_("stance foot vertical moment m_z (N m)",
                   {{"measured", {1.0f, 0.55f, 0.1f}}, {"controller", {0.35f, 0.75f, 1.0f}}}, kPlotWindow_s,
                   kPlotSample_s, 1.0, 200.0),
      shoulder_plot_("shoulder flexion (deg, forward +)",
                     {{"left", {0.3f, 0.85f, 0.35f}}, {"right", {0.95f, 0.35f, 0.6f}}}, kPlotWindow_s, kPlotSample_s,
                     5.0, 180.0),
      pacer_(config.sim.timestep, kMaxCatchUp_s) {
  // The display model first: a body MuJoCo rejects is reported before a window opens.
  model_ = makeDisplayModel(model::buildHumanModel(config_.body), config_);
  data_.reset(mj_makeData(model_.get()));
  pelvis_body_ = mj_name2id(model_.get(), mjOBJ_BODY, model::names::kPelvis);
  if (pelvis_body_ < 0) throw RenderError("the model has no body named '" + std::string(model::names::kPelvis) + "'");
  const double h = config_.body.height_m;
  default_view_ = view_ = CameraView{120.0, -10.0, 1.7 * h, 0.0, 0.5 * h};
  gl_ = std::make_unique<SceneWindow>(*model_, options_.width, options_.height, "armswing view", this, onKey, onScroll);
  // Sites (sole centres) are the controller's markers, not part of the body's look.
  for (int g = 0; g < mjNGROUP; ++g) gl_->option.sitegroup[g] = 0;
  pending_keys_.reserve(64);
  screenshot_taken_.assign(options_.screenshots.size(), false);
  key_fired_.assign(options_.keys.size(), false);
}

Viewer::~Viewer() {
  // A walk still being planned finishes on its thread before the window goes.
  if (planning_.valid()) planning_.wait();
}

void Viewer::onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  static_cast<Viewer*>(glfwGetWindowUserPointer(window))->pending_keys_.push_back(key);
}

void Viewer::onScroll(GLFWwindow* window, double, double dy) {
  CameraView& v = static_cast<Viewer*>(glfwGetWindowUserPointer(window))->view_;
  v.distance_m = std::clamp(v.distance_m * std::pow(0.9, dy), 0.5, 20.0);
}

void Viewer::startPlanning() {
  if (planning_.valid()) return;
  planning_started_ = wallSeconds();
  std::printf("armswing_view: planning the walk (%s)...\n", conditionLabel(config_).c_str());
  std::fflush(stdout);
  planning_ = std::async(std::launch::async, [config = config_] { return std::make_unique<WalkSession>(config); });
}

void Viewer::collectPlanned() {
  if (!planning_.valid() || planning_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  session_ = planning_.get();
  // Keys pressed while it was planned (M) apply from its first tick, without a ramp.
  ramp_t0_ = NAN;
  applyPolicy(0.0);
  moment_plot_.clear();
  shoulder_plot_.clear();
  pacer_.reset();
  paused_ = false;
  reported_end_ = false;
  rate_ = 0.0;
  rate_wall_mark_ = wallSeconds();
  rate_sim_mark_ = simTime();
  std::printf("armswing_view: walk planned in %.1f s: %d steps, %.1f s, %s\n", wallSeconds() - planning_started_,
              config_.gait.steps, session_->endTime(), conditionLabel(config_).c_str());
  std::fflush(stdout);
}

void Viewer::handleKey(int key) {
  switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: glfwSetWindowShouldClose(gl_->window, GLFW_TRUE); return;
    case GLFW_KEY_H:
    case GLFW_KEY_F1: show_help_ = !show_help_; return;
    case GLFW_KEY_C: view_ = default_view_; return;
    case GLFW_KEY_SPACE:
      paused_ = !paused_;
      pacer_.reset();
      std::printf("t = %.3f s: %s\n", simTime(), paused_ ? "paused" : "resumed");
      break;
    case GLFW_KEY_S:
      speed_index_ = (speed_index_ + 1) % kSpeeds.size();
      pacer_.reset();
      std::printf("t = %.3f s: speed %gx\n", simTime(), kSpeeds[speed_index_]);
      break;
    case GLFW_KEY_M:
    case GLFW_KEY_F:
    case GLFW_KEY_Z: {
      const bool zero = key == GLFW_KEY_Z || (key == GLFW_KEY_M && config_.control.foot_moment == FootMomentMode::Free);
      const bool was_free = config_.control.foot_moment == FootMomentMode::Free;
      config_.control.foot_moment = zero ? FootMomentMode::Zero : FootMomentMode::Free;
      const bool walking = session_ && !planning_.valid() && simTime() > 0.0;
      if (!zero) ramp_t0_ = NAN;
      if (zero && was_free && walking) ramp_t0_ = simTime();
      if (walking) {
        applyPolicy(simTime());
        moment_plot_.setMarker(simTime());
        shoulder_plot_.setMarker(simTime());
      }
      if (std::isfinite(ramp_t0_) && zero && was_free) {
        std::printf("t = %.3f s: %s (|m_z| bound ramps from %g N m to 0 over %g s)\n", simTime(),
                    conditionLabel(config_).c_str(), kZeroRampFrom_Nm, kZeroRamp_s);
      } else {
        std::printf("t = %.3f s: %s\n", simTime(), conditionLabel(config_).c_str());
      }
      break;
    }
    case GLFW_KEY_R:
      if (planning_.valid()) return;
      std::printf("t = %.3f s: reset\n", simTime());
      startPlanning();
      break;
    default: return;
  }
  std::fflush(stdout);
}

void Viewer::handleMouse() {
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(gl_->window, &x, &y);
  const bool down = glfwGetMouseButton(gl_->window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  if (down && dragging_) {
    view_.azimuth_deg -= 0.3 * (x - cursor_x_);
    view_.elevation_deg = std::clamp(view_.elevation_deg - 0.3 * (y - cursor_y_), -89.0, 89.0);
  }
  dragging_ = down;
  cursor_x_ = x;
  cursor_y_ = y;
}

void Viewer::applyPolicy(double t_s) {
  if (!session_) return;
  wbc::FootMomentPolicy policy = experiment::footMomentPolicy(config_.control, session_->human().foot_width_m,
                                                                   session_->world().feetFriction());
  if (std::isfinite(ramp_t0_)) {
    policy.limit_Nm = rampBound(ramp_t0_, t_s);
    if (policy.limit_Nm <= 0.0) ramp_t0_ = NAN;
  }
  session_->controller().setFootMomentPolicy(policy);
}

double Viewer::simTime() const { return session_ ? session_->world().data()->time : 0.0; }

double Viewer::nextScreenshotTime() const {
  double next = INFINITY;
  for (size_t i = 0; i < options_.screenshots.size(); ++i) {
    if (!screenshot_taken_[i]) next = std::min(next, options_.screenshots[i].at_s);
  }
  return next;
}

void Viewer::advance(double wall_dt_s) {
  if (!session_ || planning_.valid() || session_->status() != SessionStatus::Running || paused_) return;
  const double dt = config_.sim.timestep;
  int due = pacer_.ticksDue(wall_dt_s, kSpeeds[speed_index_]);
  // Stop at the next screenshot time so it shows that very moment.
  const double t_shot = nextScreenshotTime();
  if (std::isfinite(t_shot)) due = std::min(due, std::max(0, static_cast<int>(std::ceil((t_shot - simTime()) / dt - 1e-9))));
  const double budget_end = wallSeconds() + std::clamp(2.0 * draw_s_, kStepBudgetMin_s, kStepBudgetMax_s);
  int ran = 0;
  while (ran < due) {
    if (std::isfinite(ramp_t0_)) applyPolicy(simTime());
    const SessionStatus status = session_->tick();
    if (status != SessionStatus::Running && status != SessionStatus::Finished) break;
    ++ran;
    const experiment::TickRecord& r = session_->record();
    // Single support: the stance foot; double support: the foot carrying more weight.
    const int single = r.contacts.stanceFoot();
    const int stance = single >= 0 ? single : (r.wrench_meas[0].f_W.z() >= r.wrench_meas[1].f_W.z() ? 0 : 1);
    const double moment[2] = {r.wrench_meas[stance].m_W_sole.z(), r.wrench_pred[stance][5]};
    const double shoulder[2] = {kRadToDeg * r.shoulder_flex[0], kRadToDeg * r.shoulder_flex[1]};
    moment_plot_.push(r.time, moment);
    shoulder_plot_.push(r.time, shoulder);
    // Keys scripted for this time act now, between ticks.
    for (size_t i = 0; i < options_.keys.size(); ++i) {
      if (!key_fired_[i] && options_.keys[i].at_s <= simTime() + 1e-9) {
        key_fired_[i] = true;
        handleKey(options_.keys[i].glfw_key);
      }
    }
    if (status != SessionStatus::Running || paused_ || planning_.valid()) break;
    if ((ran & 15) == 0 && wallSeconds() > budget_end) break;
  }
  pacer_.ran(due, ran);
  if (session_->status() != SessionStatus::Running && !reported_end_) {
    reported_end_ = true;
    std::printf("t = %.3f s: walk %s%s%s (%d steps)\n", simTime(), statusName(session_->status()),
                session_->reason().empty() ? "" : ": ", session_->reason().c_str(), session_->stepsCompleted());
    std::fflush(stdout);
  }
}

void Viewer::draw() {
  const auto [width, height] = gl_->framebufferSize();
  const mjrRect full{0, 0, width, height};
  const int plot_width = std::max(320, static_cast<int>(kPlotColumnShare * width));
  const mjrRect scene_rect{0, 0, std::max(1, width - plot_width), height};
  mjr_setBuffer(mjFB_WINDOW, &gl_->context);
  mjr_rectangle(full, 0.1f, 0.1f, 0.12f, 1.0f);

  if (session_) {
    const mjData* d = session_->world().data();
    mju_copy(data_->qpos, d->qpos, model_->nq);
    mju_copy(data_->qvel, d->qvel, model_->nv);
    data_->time = d->time;
    mj_forward(model_.get(), data_.get());
    followPelvis(*model_, *data_, pelvis_body_, view_, gl_->camera);
    mjv_updateScene(model_.get(), data_.get(), &gl_->option, nullptr, &gl_->camera, mjCAT_ALL, &gl_->scene);
    mjr_render(scene_rect, &gl_->scene, &gl_->context);
  }

  // Plots: the column on the right, moment above shoulders.
  const int top_height = height / 2;
  moment_plot_.draw(mjrRect{scene_rect.width, height - top_height, plot_width, top_height}, gl_->context);
  shoulder_plot_.draw(mjrRect{scene_rect.width, 0, plot_width, height - top_height}, gl_->context);

  // State, top left.
  char right[512];
  const double speed = kSpeeds[speed_index_];
  const SessionStatus status = session_ ? session_->status() : SessionStatus::Running;
  const char* state = planning_.valid() ? "planning..." : !session_ ? "starting" : status != SessionStatus::Running ? statusName(status)
                                                      : paused_ ? "paused" : "walking";
  char rate[64] = "";
  if (session_ && !paused_ && !planning_.valid() && status == SessionStatus::Running && rate_ > 0.0 &&
      rate_ < 0.9 * speed) {
    std::snprintf(rate, sizeof(rate), " (this computer keeps up %.2fx, %.0f fps)", rate_, fps_);
  }
  std::string mode = modeText(config_);
  if (std::isfinite(ramp_t0_)) {
    char ramp[64];
    std::snprintf(ramp, sizeof(ramp), "ZERO (ramping in: |stance m_z| <= %.1f N m)", rampBound(ramp_t0_, simTime()));
    mode = ramp;
  }
  std::snprintf(right, sizeof(right), "%s\n%.2f / %.2f s\n%gx%s\n%d / %d\n%s", mode.c_str(), simTime(),
                session_ ? session_->endTime() : 0.0, speed, rate, session_ ? session_->stepsCompleted() : 0,
                config_.gait.steps, state);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, scene_rect, "foot moment\ntime\nspeed\nsteps\nstatus", right, &gl_->context);

  // Keys, bottom left.
  if (show_help_) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, scene_rect, "M\nSpace\nS\nR\nC, drag, wheel\nH\nEsc",
                "foot moment free <-> zero\npause / resume\nspeed 1x 0.5x 0.25x 0.1x\nreset (restart the walk)\n"
                "camera: reset, rotate, zoom\nhide this help\nquit",
                &gl_->context);
  } else {
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, scene_rect, "H", "help", &gl_->context);
  }

  drawBanner(scene_rect, height, status);
}

void Viewer::drawBanner(const mjrRect& scene_rect, int height, SessionStatus status) {
  const int banner_w = std::min(scene_rect.width - 40, 900);
  const int line_h = 2 * gl_->context.charHeight;
  const int bx = (scene_rect.width - banner_w) / 2;
  if (planning_.valid() || !session_) {
    mjr_label(mjrRect{bx, height / 2, banner_w, line_h}, mjFONT_NORMAL,
              "Planning the walk (ZMP preview + controller dry runs, a few seconds)...", 0.1f, 0.2f, 0.35f, 0.85f,
              1.0f, 1.0f, 1.0f, &gl_->context);
  } else if (status != SessionStatus::Running) {
    const bool ok = status == SessionStatus::Finished;
    char title[128];
    std::snprintf(title, sizeof(title), "Walk %s at t = %.2f s (%d/%d steps)", statusName(status), simTime(),
                  session_->stepsCompleted(), config_.gait.steps);
    const int big_h = 2 * gl_->context.charHeightBig;
    const int y0 = height - 4 * line_h - big_h;
    mjr_label(mjrRect{bx, y0, banner_w, big_h}, mjFONT_BIG, title, ok ? 0.1f : 0.55f, ok ? 0.4f : 0.1f, 0.1f, 0.9f,
              1.0f, 1.0f, 1.0f, &gl_->context);
    const std::string why = session_->reason().empty() ? std::string("the planned steps are done") : session_->reason();
    mjr_label(mjrRect{bx, y0 - line_h, banner_w, line_h}, mjFONT_NORMAL, why.c_str(), 0.0f, 0.0f, 0.0f, 0.75f, 1.0f,
              1.0f, 1.0f, &gl_->context);
    mjr_label(mjrRect{bx, y0 - 2 * line_h, banner_w, line_h}, mjFONT_NORMAL, "press R to walk again", 0.0f, 0.0f, 0.0f,
              0.75f, 1.0f, 1.0f, 0.6f, &gl_->context);
  }
}

bool Viewer::takeDueScreenshots() {
  if (options_.screenshots.empty()) return false;
  const bool ended = session_ && !planning_.valid() && session_->status() != SessionStatus::Running;
  bool left = false;
  for (size_t i = 0; i < options_.screenshots.size(); ++i) {
    if (screenshot_taken_[i]) continue;
    const ScreenshotRequest& s = options_.screenshots[i];
    if (!session_ || planning_.valid() || !(ended || simTime() >= s.at_s - 0.5 * config_.sim.timestep)) {
      left = true;
      continue;
    }
    const auto [width, height] = gl_->savePng(s.path);
    screenshot_taken_[i] = true;
    std::printf("%s: %dx%d at t = %.3f s%s\n", s.path.c_str(), width, height, simTime(),
                ended && simTime() < s.at_s ? " (the walk ended before the time asked)" : "");
    std::fflush(stdout);
  }
  return !left;
}

int Viewer::run() {
  startPlanning();
  const double start = wallSeconds();
  double last = start;
  rate_wall_mark_ = start;
  while (!glfwWindowShouldClose(gl_->window)) {
    const double frame_start = wallSeconds();
    glfwPollEvents();
    handleMouse();
    // Keys the callback queued during glfwPollEvents, acted on here in the loop.
    for (size_t i = 0; i < pending_keys_.size(); ++i) handleKey(pending_keys_[i]);
    pending_keys_.clear();
    collectPlanned();
    advance(frame_start - last);
    last = frame_start;
    ++frames_since_mark_;
    if (frame_start - rate_wall_mark_ >= 0.5) {
      rate_ = (simTime() - rate_sim_mark_) / (frame_start - rate_wall_mark_);
      fps_ = frames_since_mark_ / (frame_start - rate_wall_mark_);
      frames_since_mark_ = 0;
      rate_wall_mark_ = frame_start;
      rate_sim_mark_ = simTime();
    }
    const double draw_start = wallSeconds();
    draw();
    const bool all_taken = takeDueScreenshots();
    glfwSwapBuffers(gl_->window);
    // Drawing and presenting (software OpenGL does its work here; vsync waits here).
    draw_s_ = wallSeconds() - draw_start;
    if (all_taken) return 0;
    if (options_.timeout_s > 0.0 && wallSeconds() - start >= options_.timeout_s) {
      for (size_t i = 0; i < options_.screenshots.size(); ++i) {
        if (screenshot_taken_[i]) continue;
        std::fprintf(stderr,
                     "armswing_view: timeout after %.1f s: screenshot '%s' at t = %.2f s not taken (the walk reached "
                     "t = %.2f s)\n",
                     options_.timeout_s, options_.screenshots[i].path.c_str(), options_.screenshots[i].at_s, simTime());
        return 1;
      }
      return 0;
    }
    const double spare = 1.0 / kMaxFps - (wallSeconds() - frame_start);
    if (spare > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(spare));
  }
  return 0;
}

}  // namespace

int keyFromName(const std::string& name) {
  if (name.size() == 1 && std::isalpha(static_cast<unsigned char>(name[0]))) {
    return GLFW_KEY_A + (std::tolower(static_cast<unsigned char>(name[0])) - 'a');
  }
  for (const NamedKey& k : kNamedKeys) {
    if (name == k.name) return k.code;
  }
  throw InputError("unknown key '" + name + "'; allowed: a letter (m, s, r, h, c, q, f, z), space, esc");
}

std::string viewerKeysHelp() {
  return "Keys:\n"
         "  M       foot moment free <-> zero (F: free, Z: zero). To free: from the next tick. To zero while\n"
         "          walking: the |m_z| bound ramps from 25 N m to 0 over 2 s (at once, the walk falls)\n"
         "  Space   pause / resume\n"
         "  S       speed 1x -> 0.5x -> 0.25x -> 0.1x\n"
         "  R       reset: plan and restart the walk (in the foot-moment mode now selected)\n"
         "  C       camera back to the default view (drag: rotate, wheel: zoom)\n"
         "  H, F1   show / hide the key help\n"
         "  Esc, Q  quit\n";
}

int runViewer(const experiment::Config& config, const ViewerOptions& options) {
  for (const ScreenshotRequest& s : options.screenshots) requireOutputPath(s.path);
  Viewer viewer(config, options);
  return viewer.run();
}

}  // namespace armswing::viz
