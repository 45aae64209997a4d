// The armswing_render command line: snapshots and videos of run directories, drawn offscreen by
// MuJoCo's renderer (headless: under xvfb-run).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "cli/cli_parse.hpp"
#include "sim/mujoco_support.hpp"
#include "viz/renderer.hpp"
#include "viz/snapshot_placement.hpp"

using namespace armswing;

namespace {


// Seconds since `start`.
double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// `dir/name`, the default output beside a run's files.
std::string inRunDir(const std::string& dir, const char* name) { return (std::filesystem::path(dir) / name).string(); }

// snapshots' --at, --step and --camera.
void addPlacementOptions(CLI::App& snap, viz::SnapshotOptions& options) {
  snap.add_option("--at", options.at, "Times of the poses, s, e.g. --at 4.2,4.5,4.8 (one tile each)")->delimiter(',');
  snap.add_option("--step", options.step, "Show this step's single support (start, middle, end)")
      ->check(CLI::PositiveNumber)
      ->excludes("--at");
  snap.add_option("--camera", options.camera, "Camera: oblique, side, front, top or follow")
      ->capture_default_str()
      ->check(CLI::IsMember(viz::cameraPresetNames()));
}

}  // namespace

int main(int argc, char** argv) {
  sim::installMujocoHandlers();
  CLI::App app{"armswing_render: pictures of armswing run directories with MuJoCo's renderer, offscreen.\n"
               "Headless: xvfb-run -a -s \"-screen 0 1920x1080x24\" armswing_render ..."};
  app.require_subcommand(1);

  std::string run_dir, free_dir, zero_dir, out;
  int width = 1280, height = 720, pair_width = 1280, pair_height = 1280, video_width = 1280, video_height = 720;
  double fps = 30.0, speed = 1.0;
  viz::RenderQuality video_quality = viz::kVideoQuality;
  viz::SnapshotOptions snap_options;
  std::string video_camera = "side";

  CLI::App* snap = app.add_subcommand("snapshots", "Poses side by side as a PNG: by default the start, middle and end "
                                                   "of a left stance from the middle of the steady state; --at or "
                                                   "--step place them. A run that did not finish carries a banner");
  snap->add_option("RUN_DIR", run_dir, "Run directory written by armswing walk")->required();
  snap->add_option("--out", out, "PNG to write (default: RUN_DIR/snapshots.png)");
  snap->add_option("--width", width, "Image width, pixels")->capture_default_str()->check(CLI::Range(48, 8192));
  snap->add_option("--height", height, "Image height, pixels")->capture_default_str()->check(CLI::Range(16, 8192));
  addPlacementOptions(*snap, snap_options);

  CLI::App* pair = app.add_subcommand("snapshots_pair", "The three poses of two runs, free foot moment above zero "
                                                        "(the paper's Figs. 6 and 7), as one PNG");
  pair->add_option("FREE_DIR", free_dir, "Run directory of the free foot moment walk")->required();
  pair->add_option("ZERO_DIR", zero_dir, "Run directory of the zero foot moment walk")->required();
  pair->add_option("--out", out, "PNG to write")->required();
  pair->add_option("--width", pair_width, "Image width, pixels")->capture_default_str()->check(CLI::Range(48, 8192));
  pair->add_option("--height", pair_height, "Image height (both rows), pixels")
      ->capture_default_str()
      ->check(CLI::Range(32, 8192));

  CLI::App* video = app.add_subcommand("video", "The whole run as an H.264 MP4, the camera following the pelvis; a run "
                                               "that did not finish carries a banner");
  video->add_option("RUN_DIR", run_dir, "Run directory written by armswing walk")->required();
  video->add_option("--out", out, "MP4 to write (default: RUN_DIR/video.mp4)");
  video->add_option("--width", video_width, "Frame width, pixels (even)")->capture_default_str()->check(CLI::Range(16, 8192));
  video->add_option("--height", video_height, "Frame height, pixels (even)")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  video->add_option("--fps", fps, "Frames per second")->capture_default_str()->check(CLI::Range(1.0, 240.0));
  video->add_option("--speed", speed, "Simulated seconds per video second")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 100.0));
  video->add_option("--camera", video_camera, "Camera: oblique, side, front, top or follow")
      ->capture_default_str()
      ->check(CLI::IsMember(viz::cameraPresetNames()));
  video->add_option("--multisamples", video_quality.multisamples, "Anti-aliasing samples per pixel (0: none; 4: the snapshots')")
      ->capture_default_str()
      ->check(CLI::Range(0, 16));
  video->add_option("--shadow-size", video_quality.shadow_size, "Shadow map size, pixels (the snapshots': 4096)")
      ->capture_default_str()
      ->check(CLI::Range(64, 16384));

  if (const auto status = armswing::cli::parseCommandLine(app, argc, argv)) return *status;

  const auto start = std::chrono::steady_clock::now();
  return armswing::cli::runCommand("armswing_render", [&] {
    if (*snap) {
      const std::string path = out.empty() ? inRunDir(run_dir, "snapshots.png") : out;
      const viz::SnapshotShown s = viz::renderSnapshots(run_dir, path, width, height, snap_options);
      std::printf("%s: %dx%d, %s, camera %s, %.1f s\n", path.c_str(), width, height, s.what.c_str(),
                  snap_options.camera.c_str(), secondsSince(start));
      if (!s.banner.empty()) std::printf("  the run did not finish: %s\n", s.banner.c_str());
    } else if (*pair) {
      const auto s = viz::renderSnapshotsPair(free_dir, zero_dir, out, pair_width, pair_height);
      std::printf("%s: %dx%d, top: %s; bottom: %s, %.1f s\n", out.c_str(), pair_width, pair_height, s[0].what.c_str(),
                  s[1].what.c_str(), secondsSince(start));
    } else if (*video) {
      const std::string path = out.empty() ? inRunDir(run_dir, "video.mp4") : out;
      const viz::VideoOptions options{video_width, video_height, fps,          speed,
                                      static_cast<bool>(::isatty(STDERR_FILENO)), video_quality, video_camera};
      const int frames = viz::renderVideo(run_dir, path, options);
      std::printf("%s: %d frames %dx%d at %g fps (%.1f s of video), %.1f s\n", path.c_str(), frames, video_width,
                  video_height, fps, frames / fps, secondsSince(start));
    }
    return 0;
  });
}
