#include "viz/glfw_display.hpp"

#include <GLFW/glfw3.h>

#include <cstdlib>

#include "viz/errors.hpp"

namespace armswing::viz {

namespace {

// The last message GLFW reported.
std::string g_glfw_error;

// GLFW error callback: keeps the message for the exception.
void onGlfwError(int code, const char* description) { g_glfw_error = description ? description : "unknown error"; }

// $DISPLAY, or "" when unset.
std::string displayName() {
  const char* display = std::getenv("DISPLAY");
  return display ? display : "";
}

}  // namespace

void initGlfw(const std::string& program) {
  const std::string display = displayName();
  const std::string headless = "xvfb-run -a -s \"-screen 0 1920x1080x24\" " + program + " ...";
  if (display.empty()) {
    throw RenderError("no display (DISPLAY is not set): run on a desktop, or under a virtual X server, e.g. " +
                      headless + " (Debian: apt-get install xvfb xauth)");
  }
  glfwSetErrorCallback(onGlfwError);
  if (glfwInit() != GLFW_TRUE) {
    throw RenderError("cannot open the X display '" + display + "' (GLFW: " + g_glfw_error +
                      "): is the X server running? Headless: " + headless);
  }
}

GLFWwindow* createGlfwWindow(int width, int height, const std::string& title, bool visible, bool double_buffered) {
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, double_buffered ? GLFW_TRUE : GLFW_FALSE);
  // No multisampling: software OpenGL (Mesa's llvmpipe, as under Xvfb) draws a 4x multisampled
  // 1280x720 window at 1-2 frames per second, a plain one at real-time rates.
  glfwWindowHint(GLFW_SAMPLES, 0);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) {
    const std::string why = g_glfw_error;
    glfwTerminate();
    throw RenderError("no OpenGL context on display '" + displayName() + "' (GLFW: " + why +
                      "): install Mesa's OpenGL drivers (apt-get install libgl1-mesa-dri)");
  }
  glfwMakeContextCurrent(window);
  return window;
}

}  // namespace armswing::viz
