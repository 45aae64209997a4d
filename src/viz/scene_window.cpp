#include "viz/scene_window.hpp"

#include <GLFW/glfw3.h>

#include "viz/glfw_display.hpp"
#include "viz/renderer.hpp"

namespace armswing::viz {

SceneWindow::SceneWindow(const mjModel& model, int width, int height, const std::string& title, void* owner,
                         KeyCallback on_key, ScrollCallback on_scroll) {
  mjv_defaultScene(&scene);
  mjv_defaultCamera(&camera);
  mjv_defaultOption(&option);
  mjr_defaultContext(&context);
  initGlfw("armswing_view");
  window = createGlfwWindow(width, height, title, true, true);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(window, owner);
  glfwSetKeyCallback(window, on_key);
  glfwSetScrollCallback(window, on_scroll);
  try {
    mjv_makeScene(&model, &scene, 2000);
    // Text readable but not crowding the body: larger on large windows.
    mjr_makeContext(&model, &context, height >= 1000 ? mjFONTSCALE_150 : mjFONTSCALE_100);
  } catch (...) {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    glfwDestroyWindow(window);
    glfwTerminate();
    throw;
  }
}

SceneWindow::~SceneWindow() {
  mjr_freeContext(&context);
  mjv_freeScene(&scene);
  glfwDestroyWindow(window);
  glfwTerminate();
}

std::pair<int, int> SceneWindow::framebufferSize() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  return {width, height};
}

std::pair<int, int> SceneWindow::savePng(const std::string& path) {
  const auto [width, height] = framebufferSize();
  pixels_.resize(3 * static_cast<size_t>(width) * height);
  mjr_readPixels(pixels_.data(), nullptr, mjrRect{0, 0, width, height}, &context);
  writePng(fromBottomUp(pixels_.data(), width, height), path);
  return {width, height};
}

}  // namespace armswing::viz
