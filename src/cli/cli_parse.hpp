// Command-line parsing shared by the executables (armswing, armswing_render, armswing_view), in a
// room of its own below both app/ and viz/ so that neither includes the other:
// CLI11's parse with the project's exit statuses (a parse error says what the user likely meant),
// and the catch chain that turns what a command throws into a message and an exit status.
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/config.hpp"
#include "experiment/interrupt.hpp"

namespace armswing::cli {

// Exit status for bad input on the command line or in a config.
inline constexpr int kExitBadInput = 2;

// Exit status for a bug: an internal invariant broke (a std::logic_error that is not bad input).
inline constexpr int kExitInternalError = 3;

// Exit status after Ctrl-C (128 + SIGINT).
inline constexpr int kExitInterrupted = 130;

// The program's name as typed, without its folder ("armswing").
inline std::string programName(const CLI::App& app) {
  const std::string& name = app.get_name();
  return name.substr(name.rfind('/') + 1);
}

// " (did you mean 'X'?)" for the candidate nearest to `name`, "" when none is close.
inline std::string didYouMean(const std::string& name, const std::vector<std::string>& candidates) {
  const std::optional<std::size_t> i = experiment::closestMatch(name, candidates);
  return i ? " (did you mean '" + candidates[*i] + "'?)" : "";
}

// The names of `app`'s subcommands (option groups, which CLI11 keeps as unnamed ones, left out).
inline std::vector<std::string> subcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (!sub->get_name().empty()) names.push_back(sub->get_name());
  return names;
}

// Every spelling of `app`'s options: "--config", "-h", ...
inline std::vector<std::string> optionNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : app.get_options()) {
    for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : opt->get_snames()) names.push_back("-" + s);
  }
  return names;
}

// `e`'s message, and what the user likely meant: an unknown subcommand is named with the real
// ones listed; an unknown option gets the nearest option of the (sub)command it was given to, or
// that command's options listed.
inline std::string explainParseError(const CLI::App& app, const CLI::ParseError& e) {
  const std::vector<std::string> left = app.remaining();
  const auto word = std::find_if(left.begin(), left.end(), [](const std::string& a) { return !a.starts_with('-'); });
  const std::vector<std::string> subs = subcommandNames(app);
  if (!subs.empty() && app.get_subcommands().empty() && word != left.end())
    return "unknown subcommand '" + *word + "'" + didYouMean(*word, subs) +
           "; allowed: " + CLI::detail::join(subs, ", ");
  if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr) return e.what();
  std::string msg = e.what();
  std::string command = programName(app);
  for (const CLI::App* at = &app; at != nullptr;
       at = at->get_subcommands().empty() ? nullptr : at->get_subcommands().front()) {
    if (at != &app) command += " " + at->get_name();
    const std::vector<std::string> options = optionNames(*at);
    for (const std::string& extra : at->remaining()) {
      if (!extra.starts_with('-')) continue;
      const std::string option = extra.substr(0, extra.find('='));
      const std::string guess = didYouMean(option, options);
      msg += "\n'" + option + "' is not an option of `" + command + "`" +
             (guess.empty() ? "; allowed: " + CLI::detail::join(options, " ") : guess);
    }
  }
  return msg;
}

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
    app.exit(CLI::ParseError(explainParseError(app, e), kExitBadInput));
    return kExitBadInput;
  }
  return std::nullopt;
}

// Runs `command` and returns its exit status. What it throws is printed on stderr after
// "PROGRAM: " and ends the program with kExitInterrupted (Ctrl-C), kExitBadInput (ConfigError,
// std::invalid_argument), kExitInternalError (any other std::logic_error: a bug, not the input)
// or 1 (any other std::exception, e.g. a file that cannot be written).
inline int runCommand(const std::string& program, const std::function<int()>& command) {
  try {
    return command();
  } catch (const experiment::Interrupted&) {
    std::fprintf(stderr, "\n%s: interrupted; finished run directories are kept, nothing half-written is left\n",
                 program.c_str());
    return kExitInterrupted;
  } catch (const experiment::ConfigError& e) {
    std::fprintf(stderr, "%s: config error: %s\n", program.c_str(), e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: bad input: %s\n", program.c_str(), e.what());
    return kExitBadInput;
  } catch (const std::logic_error& e) {
    std::fprintf(stderr, "%s: internal error (a bug, not your input): %s\n", program.c_str(), e.what());
    return kExitInternalError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return 1;
  }
}

}  // namespace armswing::cli
