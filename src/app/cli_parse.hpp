// Command-line parsing shared by the executables (armswing, armswing_render, armswing_view):
// CLI11's parse with the project's exit statuses.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>

namespace armswing::app {

// Exit status for bad input on the command line or in a config.
inline constexpr int kExitBadInput = 2;

// Parses argv into `app`. Returns the exit status to end with (0 after --help, kExitBadInput
// after printing a parse error), or nothing when the program should go on.
inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace armswing::app
