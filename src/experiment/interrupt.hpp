// Ctrl-C (SIGINT) and SIGTERM: long commands stop cleanly between ticks or walks, keep what is
// finished, remove what is half-written, and exit with status 130.
#pragma once

#include <stdexcept>

namespace armswing::experiment {

// Thrown where work stops because the user interrupted it.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// Installs the SIGINT/SIGTERM handlers (idempotent).
void installInterruptHandlers();

// True once SIGINT or SIGTERM arrived.
bool interruptRequested();

}  // namespace armswing::experiment
