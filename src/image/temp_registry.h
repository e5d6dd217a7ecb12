#pragma once
// The names of the temporaries being written right now, kept where a signal handler can
// reach them without allocating or locking: a second Ctrl-C removes them with unlink()
// (async-signal-safe, POSIX.1-2008 2.4.3) before _exit(), so an abandoned write leaves no
// hidden file behind.
namespace prisme {

// Records path; returns a slot for unregisterTemporary, or -1 when the path is too long
// or every slot is taken (the write still works, only the signal-time clean-up misses it).
int registerTemporary(const char* path) noexcept;
void unregisterTemporary(int slot) noexcept;

// unlink()s every registered temporary. Async-signal-safe: call from a handler only.
void removeRegisteredTemporaries() noexcept;

}  // namespace prisme
