#include "analysis/reference_cache.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/parse_number.h"
#include "image/exr_io.h"

namespace prisme::analysis {

uint64_t fnv1a64(std::string_view data) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : data) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

namespace {
// The renderer itself is part of the key: a reference made by another build (a fix in the
// transport, a different spectral projection) is a different image. The running
// executable's bytes identify the build; where they cannot be read, the version does.
std::string rendererId() {
  static const std::string id = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    if (!in) return std::string("unknown build");
    std::ostringstream s;
    s << in.rdbuf();
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(s.str())));
    return std::string("build ") + hex;
  }();
  return id;
}
}  // namespace

std::string ReferenceKey::describe() const {
  char sceneHash[17];
  std::snprintf(sceneHash, sizeof sceneHash, "%016llx",
                static_cast<unsigned long long>(fnv1a64(sceneText)));
  return std::string("prisme ") + PRISME_VERSION + " (" + rendererId() +
         ") reference; scene text " + sceneHash + "; files it reads " +
         (inputsDigest.empty() ? std::string("none") : inputsDigest) + "; " + representation +
         "; " + std::to_string(spp) + " spp; seed " + std::to_string(seed) + "; " +
         std::to_string(width) + "x" + std::to_string(height) + "; " + sampler + " sampler";
}

uint64_t ReferenceKey::hash() const {
  return fnv1a64(describe());
}

std::string referenceCachePath(const std::string& dir, const ReferenceKey& key) {
  char name[40];
  std::snprintf(name, sizeof name, "reference-%016llx.exr",
                static_cast<unsigned long long>(key.hash()));
  return (std::filesystem::path(dir) / name).string();
}

std::optional<CachedReference> loadReference(const std::string& path, const ReferenceKey& key) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  try {
    ExrImage exr = readExr(path);
    auto k = exr.stringAttributes.find("prisme:cacheKey");
    if (k == exr.stringAttributes.end() || k->second != key.describe()) return std::nullopt;
    if (exr.width != key.width || exr.height != key.height) return std::nullopt;
    CachedReference ref;
    ref.halves.a = fromExr(exr, "A.");
    ref.halves.b = fromExr(exr, "B.");
    std::optional<double> seconds =
        parseWhole<double>(exr.stringAttributes.at("prisme:referenceSeconds"));
    if (!seconds || !std::isfinite(*seconds) || *seconds < 0.0) return std::nullopt;
    ref.seconds = *seconds;
    return ref;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged cache entry is re-rendered, not an error
  }
}

void storeReference(const std::string& path, const ReferenceKey& key, const CachedReference& ref) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  ExrImage exr;
  exr.width = ref.halves.a.width;
  exr.height = ref.halves.a.height;
  addXyzChannels(exr, ref.halves.a, "A.");
  addXyzChannels(exr, ref.halves.b, "B.");
  exr.stringAttributes["prisme:cacheKey"] = key.describe();
  exr.stringAttributes["prisme:referenceSeconds"] = std::to_string(ref.seconds);
  writeExr(path, exr);
}

void roundToFloat(XyzImage& image) {
  for (Vec3d& v : image.pixels)
    for (int c = 0; c < 3; ++c) v[c] = static_cast<float>(v[c]);
}

}  // namespace prisme::analysis
