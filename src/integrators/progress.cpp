#include "integrators/progress.h"

#include <unistd.h>

#include <cstdio>

namespace prisme {

Progress::Progress(size_t total, bool enabled)
    : total_(total), enabled_(enabled && isatty(STDERR_FILENO)) {
  start_ = lastDraw_ = std::chrono::steady_clock::now();
}

void Progress::tick(size_t count) {
  size_t done = done_ += count;
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  draw(done);
}

void Progress::draw(size_t done) {
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  double fraction = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  const int width = 40;
  int filled = static_cast<int>(fraction * width);
  std::fprintf(stderr, "\r[");
  for (int i = 0; i < width; ++i) std::fputc(i < filled ? '#' : '.', stderr);
  std::fprintf(stderr, "] %5.1f%%  %.1fs elapsed, ETA %.1fs ", 100.0 * fraction, elapsed, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  draw(total_);
  std::fprintf(stderr, "\n");
}

}  // namespace prisme
