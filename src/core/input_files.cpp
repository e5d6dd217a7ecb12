#include "core/input_files.h"

#include <algorithm>
#include <mutex>

namespace prisme {
namespace {

std::mutex mutex;
std::vector<std::filesystem::path>& files() {
  static std::vector<std::filesystem::path> recorded;
  return recorded;
}

}  // namespace

void recordInputFile(const std::filesystem::path& path) {
  std::lock_guard<std::mutex> lock(mutex);
  auto& f = files();
  if (std::find(f.begin(), f.end(), path) == f.end()) f.push_back(path);
}

std::vector<std::filesystem::path> recordedInputFiles() {
  std::lock_guard<std::mutex> lock(mutex);
  return files();
}

}  // namespace prisme
