// The two ways a picture of a walk can fail: bad input (the CLI exits 2) or a broken rendering
// environment (exit 1).
#pragma once

#include <stdexcept>

namespace armswing::viz {

// Bad input: a missing or malformed run directory or file, a bad option value (the CLI exits 2,
// as for every std::invalid_argument: cli::runCommand).
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The rendering environment failed: no display, no OpenGL, ffmpeg missing or failing (exit 1).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace armswing::viz
