// Pictures of a recorded run drawn by MuJoCo's own renderer, offscreen in a hidden GLFW window
// (headless under Xvfb + Mesa): the run read back from its directory, the three-pose snapshots of
// a left stance (the paper's Figs. 6/7), PNG output, and an H.264 video encoded by ffmpeg.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/config.hpp"
#include "sim/mujoco_support.hpp"
#include "viz/display.hpp"
#include "viz/errors.hpp"

// GLFW's window handle (the header stays free of GLFW).
struct GLFWwindow;

namespace armswing::viz {

// One contiguous stretch of timeseries.csv rows with the same support and step.
struct SupportPhase {
  // "double", "left" or "right".
  std::string support;
  // The row's `step` value.
  int step = 0;
  // Times of the first and the last row, s.
  double t_start = 0.0, t_end = 0.0;
};

// A run directory read back: its configuration, the model it walked in, and its motion.
struct Run {
  // The run directory as given.
  std::string dir;
  // config.yaml.
  experiment::Config config;
  // Human + floor as simulated (floor patch placed), with a checkered floor and a sky for display.
  sim::ModelPtr model;
  // qpos.csv: sample times (s, increasing) and one full qpos (nq values) per sample.
  std::vector<double> times;
  std::vector<std::vector<double>> qpos;
  // timeseries.csv's support and step columns as phases, in time order.
  std::vector<SupportPhase> phases;

  // Index of the qpos sample nearest to time t.
  size_t sampleAt(double t) const;
  // The phase holding time t (the nearest one when t is between rows); null when there are none.
  const SupportPhase* phaseAt(double t) const;
};

// Reads config.yaml, qpos.csv and timeseries.csv of `dir` and rebuilds the model; InputError names
// the missing or malformed file.
Run loadRun(const std::string& dir);

// An 8-bit RGB image, rows top to bottom.
struct Image {
  // Size in pixels.
  int width = 0, height = 0;
  // width * height * 3 bytes.
  std::vector<unsigned char> rgb;
};

// Images of equal height side by side, left to right.
Image composeRow(const std::vector<Image>& tiles);

// Images of equal width stacked, top to bottom.
Image composeColumn(const std::vector<Image>& rows);

// Writes a PNG through PATH.partial, renamed when complete; RenderError on failure.
void writePng(const Image& image, const std::string& path);

// An Image of width x height from RGB pixels read back from OpenGL (bottom row first).
Image fromBottomUp(const unsigned char* rgb_bottom_up, int width, int height);

// InputError unless `path` can take a new file: its folder exists, and nothing but a regular file
// is there already (a device or a folder must not be replaced by the rename from PATH.partial).
void requireOutputPath(const std::string& path);

// An OpenGL context current on this thread, on a hidden GLFW window; needs an X display (Xvfb
// when headless). Construct one before, and destroy it after, every OffscreenRenderer.
class GlContext {
 public:
  // Opens the display and makes the context current; RenderError naming the fix on failure.
  GlContext();
  // Destroys the window and terminates GLFW.
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

 private:
  GLFWwindow* window_ = nullptr;
};

// How finely MuJoCo draws, the two settings that cost most under software OpenGL (Mesa's
// llvmpipe draws a multisampled buffer at a third of the plain one's speed).
struct RenderQuality {
  // Samples per pixel of the offscreen buffer (anti-aliasing); 0: none.
  int multisamples = 4;
  // Width and height of the sun's shadow map, pixels.
  int shadow_size = 4096;
};

// Stills (snapshots): MuJoCo's defaults, 4x multisampling and a 4096 shadow map.
inline constexpr RenderQuality kStillQuality{4, 4096};

// Video frames: no multisampling and a 1024 shadow map, a quarter of kStillQuality's time a frame;
// at 640x360 the edges are a little stepped and the shadows a little softer, the motion as readable.
inline constexpr RenderQuality kVideoQuality{0, 1024};

// MuJoCo's renderer drawing one model into its offscreen buffer at a fixed image size.
class OffscreenRenderer {
 public:
  // Copies `model` (its offscreen buffer sized width x height, drawn at `quality`) and makes the
  // scene and the render context in the current GL context.
  OffscreenRenderer(const mjModel& model, int width, int height, const RenderQuality& quality);
  // Frees the render context (the GL context must still be current) and the scene.
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Draws the model at `qpos` (nq values) seen by `view` with the pelvis' x, and a text overlay
  // at the top left (left and right columns, may be empty); returns the RGB pixels, bottom row first.
  const std::vector<unsigned char>& render(const std::vector<double>& qpos, const CameraView& view,
                                           const std::string& overlay_left, const std::string& overlay_right);
  // Same, as a top-down Image.
  Image renderImage(const std::vector<double>& qpos, const CameraView& view, const std::string& overlay_left,
                    const std::string& overlay_right);

  // A line drawn in red across the bottom of every later image ("" for none): a run that did
  // not finish says so on every picture of it.
  void setBanner(const std::string& banner) { banner_ = banner; }

  // Image size, pixels.
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  sim::ModelPtr model_;
  sim::DataPtr data_;
  // The banner line, or "".
  std::string banner_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  int width_ = 0, height_ = 0, pelvis_body_ = -1;
  std::vector<unsigned char> pixels_;
};

// ffmpeg reading raw RGB frames (bottom row first) on a pipe and writing an H.264 MP4 (x264's
// medium preset at CRF 20: a tenth of a frame's time; veryfast saves half of that but smears the
// edges where the legs cross).
class VideoEncoder {
 public:
  // Starts ffmpeg writing PATH.partial; RenderError when ffmpeg is not installed. Ignores SIGPIPE
  // process-wide, so a dying ffmpeg makes write() fail instead of killing the process.
  VideoEncoder(const std::string& path, int width, int height, double fps);
  // Without finish(): stops ffmpeg and removes PATH.partial.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Sends one frame of width * height * 3 bytes; RenderError when ffmpeg stopped reading.
  void write(const std::vector<unsigned char>& frame_bottom_up);
  // Closes the pipe, checks ffmpeg's exit status, renames PATH.partial to PATH; RenderError on failure.
  void finish();

 private:
  std::string path_, partial_;
  size_t frame_bytes_ = 0;
  FILE* pipe_ = nullptr;
};

// Settings of a video.
struct VideoOptions {
  // Frame size, pixels (even, for yuv420p).
  int width = 1280, height = 720;
  // Frames per second of the file.
  double fps = 30.0;
  // Simulated seconds per second of video.
  double speed = 1.0;
  // Print the percentage done on stderr.
  bool progress = false;
  // Anti-aliasing and shadow map of the frames.
  RenderQuality quality = kVideoQuality;
  // Camera preset (snapshot_placement.hpp).
  std::string camera = "side";
};

// Where and when snapshots look.
struct SnapshotOptions {
  // Times of the poses, s (empty: by `step` or the default stance).
  std::vector<double> at;
  // A step whose single support to show (0: the default stance).
  int step = 0;
  // Camera preset (snapshot_placement.hpp).
  std::string camera = "oblique";
};

// What a snapshot image shows: the poses' description and the run's banner ("" if it finished).
struct SnapshotShown {
  std::string what, banner;
};

// The poses `options` place (planSnapshots), drawn side by side into one image of width x height,
// each labelled with the foot-moment condition, the pose and the time; a run that did not finish
// carries its banner. `shown` (if given) receives what was drawn.
Image snapshotRow(const Run& run, int width, int height, const SnapshotOptions& options, SnapshotShown* shown = nullptr);

// `armswing_render snapshots`: one run's poses as a PNG of width x height; returns what it shows.
SnapshotShown renderSnapshots(const std::string& run_dir, const std::string& out_png, int width, int height,
                              const SnapshotOptions& options);

// `armswing_render snapshots_pair`: two runs' rows (free above zero, each its default stance) as a
// PNG of width x height; returns what each shows.
std::array<SnapshotShown, 2> renderSnapshotsPair(const std::string& free_dir, const std::string& zero_dir, const std::string& out_png,
                         int width, int height);

// `armswing_render video`: the whole run as an MP4; returns the number of frames.
int renderVideo(const std::string& run_dir, const std::string& out_mp4, const VideoOptions& options);

}  // namespace armswing::viz
