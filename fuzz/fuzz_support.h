#pragma once
// What every libFuzzer target shares: prisme::Error is the loaders' answer to bad input and
// so a normal outcome; any other exception escapes to libFuzzer, which reports it (with
// the input) as a finding, like a crash or a sanitizer report.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/error.h"

namespace prisme::fuzz {

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `load`, swallowing prisme::Error only.
template <typename Load>
void expectErrorOrSuccess(Load&& load) {
  try {
    load();
  } catch (const prisme::Error&) {
  }
}

// An in-memory file (memfd) for the loaders that only take a path (EXR, PNG): the input is
// written to it and the loader opens /proc/self/fd/N, so no file is left on disk.
class MemoryFile {
 public:
  explicit MemoryFile(const char* name) : fd_(memfd_create(name, 0)) {
    if (fd_ < 0) throw std::runtime_error("memfd_create failed");
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  ~MemoryFile() { close(fd_); }

  // Replaces the contents with the input; returns the path to open.
  const std::string& hold(const std::uint8_t* data, std::size_t size) {
    if (ftruncate(fd_, 0) != 0) throw std::runtime_error("ftruncate failed");
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
      if (n <= 0) throw std::runtime_error("pwrite failed");
      done += static_cast<std::size_t>(n);
    }
    return path_;
  }

 private:
  int fd_;
  std::string path_;
};

}  // namespace prisme::fuzz
