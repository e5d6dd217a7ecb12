#include "image/resume_data.h"

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "core/parse_number.h"

namespace prisme {
namespace {

const char* const kPrefix = "prisme.resume.";

// "S<c>", built piecewise: `spectralName(c)` trips GCC 12's false -Wrestrict
// (PR 105329).
std::string spectralName(int c) {
  std::string name = "S";
  name += std::to_string(c);
  return name;
}

void addDoubles(ExrImage& image, const std::string& name, const std::vector<double>& values) {
  std::vector<std::uint32_t> hi(values.size()), lo(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    const auto bits = std::bit_cast<std::uint64_t>(values[i]);
    hi[i] = static_cast<std::uint32_t>(bits >> 32);
    lo[i] = static_cast<std::uint32_t>(bits);
  }
  image.uintChannelNames.push_back(kPrefix + name + ".hi");
  image.uintChannels.push_back(std::move(hi));
  image.uintChannelNames.push_back(kPrefix + name + ".lo");
  image.uintChannels.push_back(std::move(lo));
}

const std::vector<std::uint32_t>& channel(const ExrImage& image, const std::string& name,
                                          const std::string& path) {
  for (size_t i = 0; i < image.uintChannelNames.size(); ++i)
    if (image.uintChannelNames[i] == kPrefix + name) return image.uintChannels[i];
  throw Error("cannot resume from '" + path + "': the channel " + kPrefix + name + " is missing");
}

std::vector<double> readDoubles(const ExrImage& image, const std::string& name,
                                const std::string& path) {
  const auto& hi = channel(image, name + ".hi", path);
  const auto& lo = channel(image, name + ".lo", path);
  std::vector<double> values(hi.size());
  for (size_t i = 0; i < values.size(); ++i)
    values[i] = std::bit_cast<double>(static_cast<std::uint64_t>(hi[i]) << 32 | lo[i]);
  return values;
}

int intAttribute(const ExrImage& image, const std::string& name, const std::string& path) {
  auto it = image.stringAttributes.find(name);
  if (it != image.stringAttributes.end())
    if (std::optional<int> v = parseWhole<int>(it->second)) return *v;
  throw Error("cannot resume from '" + path + "': the attribute " + name +
              " is missing or not a number");
}

}  // namespace

void addResumeData(ExrImage& image, const FilmSums& sums, int sppTarget,
                   const std::string& sceneDigest) {
  const size_t n = sums.xyz.size();
  for (int c = 0; c < 3; ++c) {
    std::vector<double> plane(n);
    for (size_t i = 0; i < n; ++i) plane[i] = sums.xyz[i][c];
    addDoubles(image, std::string(1, "XYZ"[c]), plane);
  }
  for (int c = 0; c < sums.spectralChannels; ++c) {
    std::vector<double> plane(n);
    for (size_t i = 0; i < n; ++i) plane[i] = sums.spectral[i * sums.spectralChannels + c];
    addDoubles(image, spectralName(c), plane);
  }
  if (!sums.reradiated.empty())
    for (int c = 0; c < 3; ++c) {
      std::vector<double> plane(n);
      for (size_t i = 0; i < n; ++i) plane[i] = sums.reradiated[i][c];
      addDoubles(image, std::string("reradiated.") + "XYZ"[c], plane);
    }
  image.uintChannelNames.push_back(std::string(kPrefix) + "kept");
  image.uintChannels.push_back(sums.kept);
  auto& a = image.stringAttributes;
  a["prisme:resumable"] = "yes";
  a["prisme:spp"] = std::to_string(sums.sppDone);
  if (sums.sppFirst != 0) a["prisme:sppFirst"] = std::to_string(sums.sppFirst);
  a["prisme:sppTarget"] = std::to_string(sppTarget);
  a["prisme:sceneDigest"] = sceneDigest;
  a["prisme:resumeSpectralChannels"] = std::to_string(sums.spectralChannels);
  a["prisme:resumeReradiated"] = sums.reradiated.empty() ? "no" : "yes";
  a["prisme:nonFiniteSamples"] = std::to_string(sums.nonFiniteSamples);
}

FilmSums readResumeData(const ExrImage& image, const std::string& path, ResumeHeader& header) {
  const auto& a = image.stringAttributes;
  if (auto it = a.find("prisme:resumable"); it == a.end() || it->second != "yes")
    throw Error("cannot resume from '" + path +
                "': it holds no resume data (only interrupted and checkpointed renders do)");
  const auto get = [&](const std::string& name) {
    auto it = a.find(name);
    return it == a.end() ? std::string() : it->second;
  };
  header.representation = get("prisme:representation");
  header.seed = get("prisme:seed");
  header.sampler = get("prisme:sampler");
  header.integrator = get("prisme:integrator");
  header.sceneDigest = get("prisme:sceneDigest");
  header.sppDone = intAttribute(image, "prisme:spp", path);
  header.sppTarget = intAttribute(image, "prisme:sppTarget", path);
  FilmSums sums(image.width, image.height,
                intAttribute(image, "prisme:resumeSpectralChannels", path));
  sums.sppDone = header.sppDone;
  if (!get("prisme:sppFirst").empty()) sums.sppFirst = intAttribute(image, "prisme:sppFirst", path);
  if (sums.sppFirst < 0 || sums.sppFirst > sums.sppDone)
    throw Error("cannot resume from '" + path + "': its sample range " +
                std::to_string(sums.sppFirst) + " to " + std::to_string(sums.sppDone) +
                " is not a range");
  // Absent from files written before the count was kept: none counted.
  const std::string nonFinite = get("prisme:nonFiniteSamples");
  std::optional<std::uint64_t> count =
      nonFinite.empty() ? std::optional<std::uint64_t>(0) : parseWhole<std::uint64_t>(nonFinite);
  if (!count)
    throw Error("cannot resume from '" + path +
                "': the attribute prisme:nonFiniteSamples is not a number");
  sums.nonFiniteSamples = *count;
  if (!parseWhole<std::uint64_t>(header.seed))
    throw Error("cannot resume from '" + path +
                "': the attribute prisme:seed is missing or not a number");
  for (int c = 0; c < 3; ++c) {
    std::vector<double> plane = readDoubles(image, std::string(1, "XYZ"[c]), path);
    for (size_t i = 0; i < plane.size(); ++i) sums.xyz[i][c] = plane[i];
  }
  for (int c = 0; c < sums.spectralChannels; ++c) {
    std::vector<double> plane = readDoubles(image, spectralName(c), path);
    for (size_t i = 0; i < plane.size(); ++i)
      sums.spectral[i * sums.spectralChannels + c] = plane[i];
  }
  header.reradiated = get("prisme:resumeReradiated") == "yes";
  if (header.reradiated) {
    sums.reradiated.assign(sums.xyz.size(), Vec3d(0.0));
    for (int c = 0; c < 3; ++c) {
      std::vector<double> plane = readDoubles(image, std::string("reradiated.") + "XYZ"[c], path);
      for (size_t i = 0; i < plane.size(); ++i) sums.reradiated[i][c] = plane[i];
    }
  }
  sums.kept = channel(image, "kept", path);
  return sums;
}

namespace {

// FNV-1a, 64 bit (Fowler, Noll, Vo).
struct Fnv1a {
  std::uint64_t h = 14695981039346656037ull;
  void add(const unsigned char* p, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 1099511628211ull;
    }
  }
  void addFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot read '" + path + "'");
    std::vector<char> block(1 << 16);
    while (in) {
      in.read(block.data(), static_cast<std::streamsize>(block.size()));
      add(reinterpret_cast<const unsigned char*>(block.data()), static_cast<size_t>(in.gcount()));
    }
  }
  std::string hex() const {
    static const char kHex[] = "0123456789abcdef";
    std::string s(16, '0');
    std::uint64_t v = h;
    for (int i = 15; i >= 0; --i, v >>= 4) s[i] = kHex[v & 15];
    return s;
  }
};

}  // namespace

std::string fileDigest(const std::string& path) {
  Fnv1a f;
  f.addFile(path);
  return f.hex();
}

std::string contentDigest(const std::vector<std::filesystem::path>& files) {
  if (files.empty()) return "";
  Fnv1a f;
  for (const auto& path : files) {
    // A path the scene names but that is not a file (yet) counts as absent: a file
    // appearing there changes the digest too.
    std::error_code ec;
    const bool file = std::filesystem::is_regular_file(path, ec);
    const std::uintmax_t size = file ? std::filesystem::file_size(path, ec) : 0;
    const std::uint64_t mark = file && !ec ? static_cast<std::uint64_t>(size) : ~0ull;
    unsigned char bytes[8];
    for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(mark >> (8 * i));
    f.add(bytes, 8);
    if (mark != ~0ull) f.addFile(path.string());
  }
  return f.hex();
}

std::string sceneDigest(const std::string& scenePath,
                        const std::vector<std::filesystem::path>& inputs) {
  const std::string scene = fileDigest(scenePath);
  return inputs.empty() ? scene : scene + "+" + contentDigest(inputs);
}

}  // namespace prisme
