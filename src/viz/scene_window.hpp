// A visible GLFW window with MuJoCo's scene, camera, visual options and render context for one
// model: what the live viewer and the replay both draw into.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <utility>
#include <vector>

// GLFW's window handle (the header stays free of GLFW).
struct GLFWwindow;

namespace armswing::viz {

// The window and MuJoCo's drawing state for it; the GLFW session ends with it.
class SceneWindow {
 public:
  // GLFW's key and scroll callbacks.
  using KeyCallback = void (*)(GLFWwindow*, int, int, int, int);
  using ScrollCallback = void (*)(GLFWwindow*, double, double);

  // Opens a width x height window (screen pixels, vsync) titled `title` for drawing `model`, fonts
  // at 150 % on windows 1000 pixels tall or more; keys and the wheel go to `on_key` / `on_scroll`
  // with `owner` as the window's user pointer. RenderError naming the fix without a display or OpenGL.
  SceneWindow(const mjModel& model, int width, int height, const std::string& title, void* owner, KeyCallback on_key,
              ScrollCallback on_scroll);
  ~SceneWindow();
  SceneWindow(const SceneWindow&) = delete;
  SceneWindow& operator=(const SceneWindow&) = delete;

  // The frame buffer's size, pixels (width, height).
  std::pair<int, int> framebufferSize() const;
  // Writes the frame buffer as a PNG (through PATH.partial); returns its size, pixels.
  std::pair<int, int> savePng(const std::string& path);

  // The window, and MuJoCo's scene, camera, options and context drawn into it.
  GLFWwindow* window = nullptr;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;

 private:
  // The pixels read back for a PNG.
  std::vector<unsigned char> pixels_;
};

}  // namespace armswing::viz
