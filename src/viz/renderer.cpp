#include "viz/renderer.hpp"

#include "viz/snapshot_placement.hpp"

#include <GLFW/glfw3.h>
#include <lodepng.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/human_model.hpp"
#include "viz/glfw_display.hpp"

namespace armswing::viz {

namespace {

namespace fs = std::filesystem;

// The fields of one CSV line (no quoting: armswing's files have none).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// A number from a CSV field, or InputError naming the file and line.
double parseNumber(const std::string& field, const std::string& file, size_t line) {
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (field.empty() || end != field.c_str() + field.size() || !std::isfinite(v)) {
    throw InputError(file + " line " + std::to_string(line) + ": '" + field + "' is not a number");
  }
  return v;
}

// All lines of a file; InputError when it cannot be read.
std::vector<std::string> readLines(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError("cannot read '" + path + "'");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

// Reads qpos.csv into run.times and run.qpos; the row width must match the model's nq.
void readQpos(const std::string& path, Run& run) {
  const std::vector<std::string> lines = readLines(path);
  if (lines.size() < 2) throw InputError(path + ": no samples (empty file)");
  const std::vector<std::string> header = splitCsv(lines[0]);
  const size_t nq = static_cast<size_t>(run.model->nq);
  if (header.empty() || header[0] != "time") throw InputError(path + ": the header must start with 'time'");
  if (header.size() != nq + 1) {
    throw InputError(path + ": " + std::to_string(header.size() - 1) + " qpos columns, but the model has nq = " +
                     std::to_string(nq) + " (was the run made by another armswing version? re-run the walk)");
  }
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> fields = splitCsv(lines[i]);
    if (fields.size() != nq + 1) {
      throw InputError(path + " line " + std::to_string(i + 1) + ": " + std::to_string(fields.size()) +
                       " values, expected " + std::to_string(nq + 1));
    }
    const double t = parseNumber(fields[0], path, i + 1);
    if (!run.times.empty() && t <= run.times.back()) {
      throw InputError(path + " line " + std::to_string(i + 1) + ": time does not increase");
    }
    std::vector<double> q(nq);
    for (size_t k = 0; k < nq; ++k) q[k] = parseNumber(fields[k + 1], path, i + 1);
    run.times.push_back(t);
    run.qpos.push_back(std::move(q));
  }
}

// Reads timeseries.csv's time, support and step columns into run.phases.
void readPhases(const std::string& path, Run& run) {
  const std::vector<std::string> lines = readLines(path);
  if (lines.size() < 2) throw InputError(path + ": no samples (empty file)");
  const std::vector<std::string> header = splitCsv(lines[0]);
  auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(path + ": no '" + name + "' column");
    return static_cast<size_t>(it - header.begin());
  };
  const size_t c_time = column("time"), c_support = column("support"), c_step = column("step");
  const size_t needed = std::max({c_time, c_support, c_step}) + 1;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> fields = splitCsv(lines[i]);
    if (fields.size() < needed) throw InputError(path + " line " + std::to_string(i + 1) + ": too few values");
    const double t = parseNumber(fields[c_time], path, i + 1);
    const std::string& support = fields[c_support];
    if (support != "double" && support != "left" && support != "right") {
      throw InputError(path + " line " + std::to_string(i + 1) + ": support '" + support +
                       "' is not double, left or right");
    }
    const int step = static_cast<int>(parseNumber(fields[c_step], path, i + 1));
    if (!run.phases.empty() && run.phases.back().support == support && run.phases.back().step == step) {
      run.phases.back().t_end = t;
    } else {
      run.phases.push_back(SupportPhase{support, step, t, t});
    }
  }
}

// The first `width` columns of an image.
Image cropWidth(const Image& image, int width) {
  if (width >= image.width) return image;
  Image out{width, image.height, std::vector<unsigned char>(3 * static_cast<size_t>(width) * image.height)};
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(&out.rgb[3 * static_cast<size_t>(y) * width], &image.rgb[3 * static_cast<size_t>(y) * image.width],
                3 * static_cast<size_t>(width));
  }
  return out;
}

// A string the shell reads as one literal word.
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

size_t Run::sampleAt(double t) const {
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  if (it == times.begin()) return 0;
  if (it == times.end()) return times.size() - 1;
  const size_t i = static_cast<size_t>(it - times.begin());
  return (t - times[i - 1] <= times[i] - t) ? i - 1 : i;
}

const SupportPhase* Run::phaseAt(double t) const {
  const SupportPhase* best = nullptr;
  double best_gap = 0.0;
  for (const SupportPhase& p : phases) {
    const double gap = t < p.t_start ? p.t_start - t : (t > p.t_end ? t - p.t_end : 0.0);
    if (!best || gap < best_gap) {
      best = &p;
      best_gap = gap;
    }
  }
  return best;
}

Run loadRun(const std::string& dir) {
  if (!fs::exists(dir)) {
    throw InputError("run directory '" + dir + "' does not exist (make one with: armswing walk --config "
                     "configs/dynamic.yaml --out DIR)");
  }
  if (!fs::is_directory(dir)) throw InputError("'" + dir + "' is not a run directory (a folder written by armswing walk)");
  for (const char* file : {"config.yaml", "qpos.csv", "timeseries.csv"}) {
    if (!fs::exists(fs::path(dir) / file)) {
      throw InputError("run directory '" + dir + "' has no " + file + " (not a run directory, or written by an "
                       "older armswing: re-run armswing walk)");
    }
  }
  Run run;
  run.dir = dir;
  const std::string config_path = (fs::path(dir) / "config.yaml").string();
  try {
    run.config = experiment::loadConfig(config_path, {});
  } catch (const experiment::ConfigError& e) {
    throw InputError(config_path + ": " + e.what());
  }
  try {
    run.model = makeDisplayModel(model::buildHumanModel(run.config.body), run.config);
  } catch (const std::invalid_argument& e) {
    throw InputError(config_path + ": " + e.what());
  }
  readQpos((fs::path(dir) / "qpos.csv").string(), run);
  readPhases((fs::path(dir) / "timeseries.csv").string(), run);
  return run;
}

Image composeRow(const std::vector<Image>& tiles) {
  Image out;
  if (tiles.empty()) return out;
  out.height = tiles[0].height;
  for (const Image& t : tiles) {
    if (t.height != out.height) throw std::invalid_argument("composeRow: tiles of different heights");
    out.width += t.width;
  }
  out.rgb.resize(3 * static_cast<size_t>(out.width) * out.height);
  int x0 = 0;
  for (const Image& t : tiles) {
    for (int y = 0; y < t.height; ++y) {
      std::memcpy(&out.rgb[3 * (static_cast<size_t>(y) * out.width + x0)], &t.rgb[3 * static_cast<size_t>(y) * t.width],
                  3 * static_cast<size_t>(t.width));
    }
    x0 += t.width;
  }
  return out;
}

Image composeColumn(const std::vector<Image>& rows) {
  Image out;
  if (rows.empty()) return out;
  out.width = rows[0].width;
  for (const Image& r : rows) {
    if (r.width != out.width) throw std::invalid_argument("composeColumn: rows of different widths");
    out.height += r.height;
    out.rgb.insert(out.rgb.end(), r.rgb.begin(), r.rgb.end());
  }
  return out;
}

void writePng(const Image& image, const std::string& path) {
  const std::string partial = path + ".partial";
  const unsigned error = lodepng_encode24_file(partial.c_str(), image.rgb.data(), static_cast<unsigned>(image.width),
                                               static_cast<unsigned>(image.height));
  if (error != 0) {
    std::remove(partial.c_str());
    throw RenderError("cannot write '" + path + "': " + lodepng_error_text(error));
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(partial.c_str());
    throw RenderError("cannot write '" + path + "': " + why);
  }
}

Image fromBottomUp(const unsigned char* rgb_bottom_up, int width, int height) {
  Image image{width, height, std::vector<unsigned char>(3 * static_cast<size_t>(width) * height)};
  const size_t row = 3 * static_cast<size_t>(width);
  for (int y = 0; y < height; ++y) {
    std::memcpy(&image.rgb[row * y], &rgb_bottom_up[row * (height - 1 - y)], row);
  }
  return image;
}

void requireOutputPath(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) {
    throw InputError("output folder '" + parent.string() + "' does not exist (create it first)");
  }
  if (fs::exists(path) && !fs::is_regular_file(path)) {
    throw InputError("output '" + path + "' exists and is not a regular file");
  }
}

GlContext::GlContext() {
  initGlfw("armswing_render");
  window_ = createGlfwWindow(64, 64, "armswing_render", false, false);
}

GlContext::~GlContext() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

OffscreenRenderer::OffscreenRenderer(const mjModel& model, int width, int height, const RenderQuality& quality)
    : width_(width), height_(height) {
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  model_.reset(mj_copyModel(nullptr, &model));
  if (!model_) throw RenderError("cannot copy the model for rendering");
  model_->vis.global.offwidth = width;
  model_->vis.global.offheight = height;
  model_->vis.quality.offsamples = quality.multisamples;
  model_->vis.quality.shadowsize = quality.shadow_size;
  data_.reset(mj_makeData(model_.get()));
  pelvis_body_ = mj_name2id(model_.get(), mjOBJ_BODY, model::names::kPelvis);
  if (pelvis_body_ < 0) throw RenderError("the model has no body named '" + std::string(model::names::kPelvis) + "'");
  // Sites (sole centres) are the controller's markers, not part of the body's look.
  for (int g = 0; g < mjNGROUP; ++g) option_.sitegroup[g] = 0;
  try {
    mjv_makeScene(model_.get(), &scene_, 2000);
    mjr_makeContext(model_.get(), &context_, mjFONTSCALE_150);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    if (context_.currentBuffer != mjFB_OFFSCREEN) {
      throw RenderError("OpenGL offers no offscreen framebuffer (install Mesa's drivers: apt-get install libgl1-mesa-dri)");
    }
    if (context_.offWidth < width || context_.offHeight < height) {
      throw RenderError("the offscreen buffer is " + std::to_string(context_.offWidth) + "x" +
                        std::to_string(context_.offHeight) + ", smaller than the image");
    }
  } catch (...) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw;
  }
  pixels_.resize(3 * static_cast<size_t>(width) * height);
  camera_.type = mjCAMERA_FREE;
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

const std::vector<unsigned char>& OffscreenRenderer::render(const std::vector<double>& qpos, const CameraView& view,
                                                            const std::string& overlay_left,
                                                            const std::string& overlay_right) {
  mju_copy(data_->qpos, qpos.data(), model_->nq);
  mju_zero(data_->qvel, model_->nv);
  mj_forward(model_.get(), data_.get());
  followPelvis(*model_, *data_, pelvis_body_, view, camera_);
  mjv_updateScene(model_.get(), data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  const mjrRect viewport{0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  if (!overlay_left.empty() || !overlay_right.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay_left.c_str(), overlay_right.c_str(), &context_);
  }
  if (!banner_.empty()) {
    mjr_overlay(mjFONT_BIG, mjGRID_BOTTOMLEFT, viewport, banner_.c_str(), nullptr, &context_);
  }
  mjr_readPixels(pixels_.data(), nullptr, viewport, &context_);
  return pixels_;
}

Image OffscreenRenderer::renderImage(const std::vector<double>& qpos, const CameraView& view,
                                     const std::string& overlay_left, const std::string& overlay_right) {
  return fromBottomUp(render(qpos, view, overlay_left, overlay_right).data(), width_, height_);
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps)
    : path_(path), partial_(path + ".partial"), frame_bytes_(3 * static_cast<size_t>(width) * height) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    throw RenderError("ffmpeg not found: install it (apt-get install ffmpeg)");
  }
  std::signal(SIGPIPE, SIG_IGN);
  char args[256];
  std::snprintf(args, sizeof(args),
                "ffmpeg -hide_banner -loglevel error -nostats -y -f rawvideo -pix_fmt rgb24 -s %dx%d -r %.6g -i - "
                "-vf vflip -pix_fmt yuv420p -c:v libx264 -preset medium -crf 20 -movflags +faststart -f mp4 ",
                width, height, fps);
  const std::string command = args + shellQuote(partial_);
  pipe_ = ::popen(command.c_str(), "w");
  if (!pipe_) throw RenderError(std::string("cannot start ffmpeg: ") + std::strerror(errno));
}

VideoEncoder::~VideoEncoder() {
  if (!pipe_) return;
  ::pclose(pipe_);
  std::remove(partial_.c_str());
}

void VideoEncoder::write(const std::vector<unsigned char>& frame_bottom_up) {
  if (frame_bottom_up.size() != frame_bytes_) throw std::invalid_argument("VideoEncoder::write: wrong frame size");
  if (std::fwrite(frame_bottom_up.data(), 1, frame_bytes_, pipe_) != frame_bytes_) {
    throw RenderError("ffmpeg stopped reading frames (see its message above)");
  }
}

void VideoEncoder::finish() {
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(partial_.c_str());
    const std::string code = status == -1 ? std::string(std::strerror(errno))
                                          : (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                               : std::string("killed by a signal"));
    throw RenderError("ffmpeg failed (" + code + "; see its message above) writing '" + path_ + "'");
  }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(partial_.c_str());
    throw RenderError("cannot write '" + path_ + "': " + why);
  }
}

Image snapshotRow(const Run& run, int width, int height, const SnapshotOptions& options, SnapshotShown* shown) {
  const SnapshotPlan plan = planSnapshots(run, options.at, options.step);
  const CameraView view = cameraPreset(run, options.camera);
  const std::string banner = endingBanner(run.dir, false);
  const int n = static_cast<int>(plan.times.size());
  const int tile_width = (width + n - 1) / n;
  OffscreenRenderer renderer(*run.model, tile_width, height, kStillQuality);
  renderer.setBanner(banner);
  std::vector<Image> tiles;
  for (int i = 0; i < n; ++i) {
    const size_t sample = run.sampleAt(plan.times[i]);
    const SupportPhase* phase = run.phaseAt(run.times[sample]);
    char right[64];
    std::snprintf(right, sizeof(right), "step %d\nt = %.2f s", phase ? phase->step : 0, run.times[sample]);
    const std::string left = conditionLabel(run.config) + "\n" + plan.captions[i];
    tiles.push_back(renderer.renderImage(run.qpos[sample], view, left, right));
  }
  if (shown) *shown = {plan.what, endingBanner(run.dir, true)};
  return cropWidth(composeRow(tiles), width);
}

SnapshotShown renderSnapshots(const std::string& run_dir, const std::string& out_png, int width, int height,
                              const SnapshotOptions& options) {
  const Run run = loadRun(run_dir);
  requireOutputPath(out_png);
  planSnapshots(run, options.at, options.step);  // a bad --at or --step fails before the display opens
  cameraPreset(run, options.camera);
  SnapshotShown shown;
  const GlContext gl;
  writePng(snapshotRow(run, width, height, options, &shown), out_png);
  return shown;
}

std::array<SnapshotShown, 2> renderSnapshotsPair(const std::string& free_dir, const std::string& zero_dir,
                                                 const std::string& out_png, int width, int height) {
  const Run free_run = loadRun(free_dir);
  const Run zero_run = loadRun(zero_dir);
  requireOutputPath(out_png);
  std::array<SnapshotShown, 2> shown;
  const GlContext gl;
  const int top = height / 2;
  const SnapshotOptions options;
  writePng(composeColumn({snapshotRow(free_run, width, top, options, &shown[0]),
                          snapshotRow(zero_run, width, height - top, options, &shown[1])}),
           out_png);
  return shown;
}

int renderVideo(const std::string& run_dir, const std::string& out_mp4, const VideoOptions& options) {
  if (options.width % 2 != 0 || options.height % 2 != 0) {
    throw InputError("video size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                     " must be even in both directions (H.264, yuv420p)");
  }
  const Run run = loadRun(run_dir);
  requireOutputPath(out_mp4);
  const CameraView view = cameraPreset(run, options.camera);
  const double dt = options.speed / options.fps;
  const int frames = static_cast<int>(std::floor((run.times.back() - run.times.front()) / dt + 1e-9)) + 1;
  const std::string condition = conditionLabel(run.config);
  const GlContext gl;
  OffscreenRenderer renderer(*run.model, options.width, options.height, options.quality);
  renderer.setBanner(endingBanner(run.dir, false));
  VideoEncoder encoder(out_mp4, options.width, options.height, options.fps);
  int shown = -1;
  for (int k = 0; k < frames; ++k) {
    const double t = run.times.front() + k * dt;
    const size_t sample = run.sampleAt(t);
    const SupportPhase* phase = run.phaseAt(run.times[sample]);
    const std::string support = phase ? phase->support + " support" : std::string();
    char right[64];
    std::snprintf(right, sizeof(right), "t = %.2f s\nstep %d", run.times[sample], phase ? phase->step : 0);
    encoder.write(renderer.render(run.qpos[sample], view, condition + "\n" + support, right));
    const int percent = static_cast<int>(100.0 * (k + 1) / frames);
    if (options.progress && percent != shown) {
      std::fprintf(stderr, "\rarmswing_render: video %3d%% (%d/%d frames)", percent, k + 1, frames);
      shown = percent;
    }
  }
  if (options.progress) std::fprintf(stderr, "\n");
  encoder.finish();
  return frames;
}

}  // namespace armswing::viz
