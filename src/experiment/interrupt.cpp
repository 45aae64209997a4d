#include "experiment/interrupt.hpp"

#include <csignal>

namespace armswing::experiment {

namespace {

volatile std::sig_atomic_t g_interrupted = 0;

// Only records the request; the work loops check it.
void onSignal(int) { g_interrupted = 1; }

}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking waitpid returns, so a batch notices at once
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interruptRequested() { return g_interrupted != 0; }

}  // namespace armswing::experiment
