// Colour texture lookups from a resident image against the same image tiled under a few
// tile-cache budgets (README, "Textures", Memory): the load time, the time per bilinear
// lookup (the taps and each tap's sigmoid, as a spectral representation reads them) for
// coherent lookups (a scan along rows, as neighbouring pixels read) and incoherent ones
// (uniform random uv), on all cores, and the cache's figures. Then trilinear lookups of a
// minified view (random uv, footprints of 1/256 to 1/64 of the width: levels 4-6 of a 4096
// texture) from a pyramid under 256, 64, 16 and 4 MB, where coarse tiles thrashed when
// making them evicted them (README, "Textures", Memory). Prints Markdown. A plain program,
// not a Google Benchmark: one texture, a few budgets, side by side.
//
//   texture_tiles            2048 x 2048 texels, a half EXR and an 8-bit PNG, 4 M lookups;
//                            trilinear: a 4096 x 4096 half EXR in 64 x 64 tiles, 4 M lookups
//   texture_tiles --quick    512 x 512, 1 M lookups; trilinear: 1024 x 1024
//   texture_tiles --trilinear    the trilinear table alone (4096 x 4096, 4 M lookups)
#include <tbb/parallel_for.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "bench_support.h"
#include "textures/image_file.h"
#include "textures/texel_file.h"
#include "textures/texture_image.h"

namespace prisme {
namespace {

void writeNoise(const std::string& path, int size, OIIO::TypeDesc type, bool tiled = false) {
  std::vector<float> v(static_cast<size_t>(size) * size * 3);
  uint32_t s = 1;
  for (float& x : v) {
    s = s * 1664525u + 1013904223u;
    x = static_cast<float>(s >> 8) / 16777216.0f;
  }
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(size, size, 3, type);
  if (tiled) spec.tile_width = spec.tile_height = 64;
  out->open(path, spec);
  out->write_image(OIIO::TypeDesc::FLOAT, v.data());
  out->close();
}

// Seconds per lookup over `n` lookups on all threads; `sink` keeps the work.
double lookupSeconds(const TextureImage& image, size_t n, bool coherent, std::atomic<float>& sink) {
  const int w = image.width();
  bench::Span span = bench::timed([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const auto& r) {
      uint32_t s = static_cast<uint32_t>(r.begin()) * 2654435761u + 1u;
      float acc = 0.0f;
      for (size_t i = r.begin(); i != r.end(); ++i) {
        Vec2 uv;
        if (coherent) {
          // Row-major scan, half a texel a lookup.
          const size_t k = i / 2;
          uv = Vec2((static_cast<float>(k % w) + 0.25f) / w,
                    (static_cast<float>((k / w) % w) + 0.5f) / w);
        } else {
          s = s * 1664525u + 1013904223u;
          const float a = static_cast<float>(s >> 8) / 16777216.0f;
          s = s * 1664525u + 1013904223u;
          uv = Vec2(a, static_cast<float>(s >> 8) / 16777216.0f);
        }
        TexelTaps taps = image.lookup(uv, TextureWrap::Repeat, TextureFilter::Bilinear);
        for (int t = 0; t < taps.count; ++t)
          acc += taps.weight[t] * image.spectrum(taps.level[t], taps.texel[t]).eval(550.0f);
      }
      sink.fetch_add(acc, std::memory_order_relaxed);
    });
  });
  return span.wall / static_cast<double>(n);
}

// Seconds per trilinear lookup (random uv, footprint uniform in [lo, hi] level-0 texels).
double trilinearSeconds(const TextureImage& image, size_t n, float lo, float hi,
                        std::atomic<float>& sink) {
  bench::Span span = bench::timed([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const auto& r) {
      uint32_t s = static_cast<uint32_t>(r.begin()) * 2654435761u + 1u;
      auto next = [&] {
        s = s * 1664525u + 1013904223u;
        return static_cast<float>(s >> 8) / 16777216.0f;
      };
      float acc = 0.0f;
      for (size_t i = r.begin(); i != r.end(); ++i) {
        const Vec2 uv(next(), next());
        const float footprint = lo + (hi - lo) * next();
        TexelTaps taps = image.lookup(uv, TextureWrap::Repeat, TextureFilter::Trilinear, footprint);
        for (int t = 0; t < taps.count; ++t)
          acc += taps.weight[t] * image.spectrum(taps.level[t], taps.texel[t]).eval(550.0f);
      }
      sink.fetch_add(acc, std::memory_order_relaxed);
    });
  });
  return span.wall / static_cast<double>(n);
}

void trilinearTable(const std::filesystem::path& dir, int size, size_t n,
                    std::atomic<float>& sink) {
  const float lo = static_cast<float>(size) / 256.0f, hi = static_cast<float>(size) / 64.0f;
  std::printf(
      "\n## Trilinear lookups of a minified view\n\n%d x %d half EXR in 64 x 64 tiles, pyramid "
      "(%.0f MB resident), %zu lookups at random uv with footprints of %.0f-%.0f texels\n\n",
      size, size, TextureImage::residentBytes(size, size, true) / 1048576.0, n,
      static_cast<double>(lo), static_cast<double>(hi));
  std::printf(
      "| store | budget MB | tiled levels | load s | ns/lookup | tiles made | streamed | evicted | "
      "peak MB |\n|---|---|---|---|---|---|---|---|---|\n");
  const std::string path = (dir / "minified.exr").string();
  writeNoise(path, size, OIIO::TypeDesc::HALF, true);
  {
    std::shared_ptr<const TextureImage> resident;
    bench::Span load = bench::timed([&] {
      DecodedImage d = readTextureFile(path, TextureEncoding::Auto);
      resident = std::make_shared<TextureImage>(d.width, d.height, std::move(d.rgb), true);
    });
    std::printf("| resident | - | 0 | %.2f | %.1f | - | - | - | - |\n", load.wall,
                1e9 * trilinearSeconds(*resident, n, lo, hi, sink));
  }
  for (double mb : {256.0, 64.0, 16.0, 4.0}) {
    TileCache::textures().setBudget(static_cast<size_t>(mb * 1048576.0));
    TileCache::textures().resetStats();
    std::shared_ptr<const TextureImage> tiled;
    size_t nonFinite = 0;
    bench::Span load = bench::timed([&] {
      tiled = TextureImage::tiled(std::make_shared<TexelFile>(path, TextureEncoding::Auto),
                                  Vec3(1.0f), true, nonFinite);
    });
    const double seconds = trilinearSeconds(*tiled, n, lo, hi, sink);
    TileCacheStats s = TileCache::textures().stats();
    std::printf("| tiled | %.0f | %d | %.2f | %.1f | %llu | %llu | %llu | %.1f |\n", mb,
                tiled->tiledLevels(), load.wall, 1e9 * seconds,
                static_cast<unsigned long long>(s.made),
                static_cast<unsigned long long>(s.streamed),
                static_cast<unsigned long long>(s.evictions), s.peakBytes / 1048576.0);
  }
}

}  // namespace
}  // namespace prisme

int main(int argc, char** argv) {
  using namespace prisme;
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const bool trilinearOnly = argc > 1 && std::strcmp(argv[1], "--trilinear") == 0;
  const int size = quick ? 512 : 2048;
  const size_t n = quick ? (1u << 20) : (4u << 20);
  const auto dir = std::filesystem::temp_directory_path() / "prisme_texture_tiles";
  std::filesystem::create_directories(dir);
  std::printf("# Texture lookups: resident against tiled\n\n%s, load %s, %s\n",
              bench::cpuModel().c_str(), bench::loadAverage().c_str(), bench::today().c_str());
  if (!trilinearOnly)
    std::printf(
        "\n## Bilinear lookups\n\n%d x %d texels (%.0f MB resident without a pyramid), %zu "
        "bilinear lookups per row\n\n| file | store | budget MB | load s | coherent ns/lookup | "
        "random ns/lookup | tiles made | evicted | peak MB "
        "|\n|---|---|---|---|---|---|---|---|---|\n",
        size, size, TextureImage::residentBytes(size, size, false) / 1048576.0, n);
  std::atomic<float> sink{0.0f};
  struct File {
    const char* name;
    OIIO::TypeDesc type;
  };
  for (File f :
       {File{"noise.exr", OIIO::TypeDesc::HALF}, File{"noise.png", OIIO::TypeDesc::UINT8}}) {
    if (trilinearOnly) break;
    const std::string path = (dir / f.name).string();
    writeNoise(path, size, f.type);
    std::shared_ptr<const TextureImage> resident;
    bench::Span load = bench::timed([&] {
      DecodedImage d = readTextureFile(path, TextureEncoding::Auto);
      resident = std::make_shared<TextureImage>(d.width, d.height, std::move(d.rgb), false);
    });
    std::printf("| %s | resident | - | %.2f | %.1f | %.1f | - | - | - |\n", f.name, load.wall,
                1e9 * lookupSeconds(*resident, n, true, sink),
                1e9 * lookupSeconds(*resident, n, false, sink));
    resident.reset();
    for (double mb : {256.0, 16.0, 2.0}) {
      TileCache::textures().setBudget(static_cast<size_t>(mb * 1048576.0));
      TileCache::textures().resetStats();
      std::shared_ptr<const TextureImage> tiled;
      size_t nonFinite = 0;
      load = bench::timed([&] {
        tiled = TextureImage::tiled(std::make_shared<TexelFile>(path, TextureEncoding::Auto),
                                    Vec3(1.0f), false, nonFinite);
      });
      const double coherent = lookupSeconds(*tiled, n, true, sink);
      const double random = lookupSeconds(*tiled, n, false, sink);
      TileCacheStats s = TileCache::textures().stats();
      std::printf("| %s | tiled | %.0f | %.2f | %.1f | %.1f | %llu | %llu | %.1f |\n", f.name, mb,
                  load.wall, 1e9 * coherent, 1e9 * random, static_cast<unsigned long long>(s.made),
                  static_cast<unsigned long long>(s.evictions), s.peakBytes / 1048576.0);
    }
  }
  trilinearTable(dir, quick ? 1024 : 4096, n, sink);
  std::printf("\n(checksum %g)\n", static_cast<double>(sink.load()));
  std::filesystem::remove_all(dir);
  return 0;
}
