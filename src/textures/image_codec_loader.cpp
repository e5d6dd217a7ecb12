// Finding and loading the image module (textures/image_codec.h says why it is one).
#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.h"
#include "textures/image_codec.h"

#ifndef PRISME_IMAGE_MODULE_BUILT
#define PRISME_IMAGE_MODULE_BUILT ""
#endif

namespace prisme {
namespace {

constexpr const char* kModuleFile = "prisme_oiio.so";

std::atomic<const ImageCodec*> g_codec{nullptr};

std::vector<std::string> candidates() {
  if (const char* forced = std::getenv("PRISME_IMAGE_MODULE"); forced && *forced) return {forced};
  std::vector<std::string> out;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back((exe.parent_path() / kModuleFile).string());
  const std::string built = PRISME_IMAGE_MODULE_BUILT;
  if (!built.empty() && (out.empty() || out.front() != built)) out.push_back(built);
  return out;
}

const ImageCodec* load() {
  std::string tried;
  for (const std::string& path : candidates()) {
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = ::dlerror();
      tried += "\n  " + path + ": " + (why ? why : "cannot be loaded");
      continue;
    }
    // Never closed: textures read from it until the program ends.
    using Entry = const ImageCodec* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(handle, "prisme_image_codec"));
    if (!entry) {
      tried += "\n  " + path + ": has no entry point prisme_image_codec";
      continue;
    }
    return entry();
  }
  throw Error(
      "image files (textures) need prisme's image module " + std::string(kModuleFile) +
      " (OpenImageIO), and it could not be loaded; tried:" + tried +
      "\n(it is built beside the prisme executable; PRISME_IMAGE_MODULE may name its path)");
}

}  // namespace

const ImageCodec& imageCodec() {
  if (const ImageCodec* c = g_codec.load(std::memory_order_acquire)) return *c;
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  if (const ImageCodec* c = g_codec.load(std::memory_order_relaxed)) return *c;
  const ImageCodec* c = load();
  g_codec.store(c, std::memory_order_release);
  return *c;
}

}  // namespace prisme
