#include "app/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <cstring>

#include "image/temp_registry.h"

namespace prisme::app {
namespace {

std::atomic<int> gSignal{0};
static_assert(std::atomic<int>::is_always_lock_free, "read and written by a signal handler");

void writeStderr(const char* text) {
  // write(2) is async-signal-safe; stdio is not.
  ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

void onSignal(int signo) {
  int expected = 0;
  if (gSignal.compare_exchange_strong(expected, signo)) {
    writeStderr("\nprisme: interrupted: finishing with the samples done so far (again to abort)\n");
    return;
  }
  removeRegisteredTemporaries();
  writeStderr("\nprisme: aborted: nothing written\n");
  ::_exit(128 + signo);
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  // Without SA_RESTART a write(2) interrupted by the signal returns EINTR, which
  // AtomicOutput::write retries; with it, reads and writes just continue.
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

const std::atomic<int>& interruptSignal() {
  return gSignal;
}

}  // namespace prisme::app
