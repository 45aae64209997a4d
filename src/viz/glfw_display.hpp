// Opening GLFW on the X display with errors that name the fix (no DISPLAY, no X server, no
// OpenGL driver), for the offscreen renderer's hidden window and the viewer's visible one.
#pragma once

#include <string>

// GLFW's window handle (the header stays free of GLFW).
struct GLFWwindow;

namespace armswing::viz {

// Initialises GLFW on $DISPLAY; RenderError naming the fix when DISPLAY is unset or the X server
// does not answer. `program` is named in the hint (e.g. "armswing_view").
void initGlfw(const std::string& program);

// A GLFW window of width x height pixels (visible or hidden, double-buffered or not) with its
// OpenGL context made current; after initGlfw. RenderError naming the fix (and GLFW terminated)
// when there is no OpenGL context.
GLFWwindow* createGlfwWindow(int width, int height, const std::string& title, bool visible, bool double_buffered);

}  // namespace armswing::viz
