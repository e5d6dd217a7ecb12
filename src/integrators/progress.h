#pragma once
// A progress bar with ETA on stderr, drawn only when stderr is a terminal.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>

namespace prisme {

class Progress {
 public:
  Progress(size_t total, bool enabled);
  void tick(size_t count = 1);
  void finish();

 private:
  void draw(size_t done);
  size_t total_;
  bool enabled_;
  std::atomic<size_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, lastDraw_;
};

}  // namespace prisme
