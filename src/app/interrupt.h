#pragma once
// Ctrl-C and SIGTERM during `prisme render`. The first signal only sets a flag (the one
// thing a handler may safely do besides a few async-signal-safe calls): the render loop
// stops at its next tile, drops the unfinished pass and the command writes what it has.
// A second signal stops at once: the handler unlinks the temporaries being written
// (image/temp_registry.h) and calls _exit, so earlier files stay and nothing is left.
#include <atomic>
#include <stdexcept>
#include <string>

namespace prisme::app {

// Installs the handlers for SIGINT and SIGTERM (idempotent).
void installInterruptHandlers();
// The number of the first signal received, or 0; what RenderOptions::cancel watches.
const std::atomic<int>& interruptSignal();

// Thrown to end a command with a given exit status after its message was printed
// (128 + signal number, as shells report a process killed by that signal).
struct ExitRequest : std::runtime_error {
  ExitRequest(int status, const std::string& message)
      : std::runtime_error(message), exitStatus(status) {}
  int exitStatus;
};

}  // namespace prisme::app
