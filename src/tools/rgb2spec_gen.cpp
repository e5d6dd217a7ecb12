// Build-time generator of the Jakob-Hanika RGB -> spectrum table for linear Rec.709 / sRGB
// under D65:  prisme_rgb2spec_gen <resolution> <output.bin>
// Layout in spectral/rgb_upsampling.h (namespace rgb2spec). Linked from a handful of spectral
// sources only, never prisme_lib, because prisme_lib embeds this program's output.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "spectral/cie.h"
#include "spectral/colorimetry.h"
#include "spectral/rgb_upsampling.h"
#include "spectral/rgb_upsampling_fit.h"
#include "spectral/spectrum_library.h"

namespace {

using namespace prisme;

struct ColumnStats {
  double worstResidual = 0.0;
  Vec3d worstRgb{0.0};
  long iterations = 0;
  int above1e3 = 0;  // fits whose ΔE exceeds 1e-3
};

// One column of the table: fixed largest channel and ratios x, y, every brightness z.
// Starting mid-scale and walking outwards lets each fit start from its neighbour's solution,
// which is only a small step away; only the middle fit starts from scratch (grey 0.5).
ColumnStats fitColumn(const RgbUpsamplingFit& fitter, int res, int channel, int xi, int yi,
                      std::vector<float>& out) {
  ColumnStats stats;
  const auto fitAt = [&](int zi, const SigmoidPolynomial& guess) {
    const double z = rgb2spec::zNode(zi, res);
    Vec3d rgb;
    rgb[channel] = z;
    rgb[(channel + 1) % 3] = z * xi / (res - 1);
    rgb[(channel + 2) % 3] = z * yi / (res - 1);
    const UpsamplingFitResult r = fitter.fit(rgb, guess);
    const size_t i = rgb2spec::coefficientIndex(channel, zi, yi, xi, res);
    out[i] = static_cast<float>(r.poly.c0);
    out[i + 1] = static_cast<float>(r.poly.c1);
    out[i + 2] = static_cast<float>(r.poly.c2);
    stats.iterations += r.iterations;
    if (r.residual > 1e-3) ++stats.above1e3;
    if (r.residual > stats.worstResidual) {
      stats.worstResidual = r.residual;
      stats.worstRgb = rgb;
    }
    return r.poly;
  };
  const int middle = res / 2;
  const SigmoidPolynomial mid = fitAt(middle, SigmoidPolynomial{});
  SigmoidPolynomial guess = mid;
  for (int zi = middle + 1; zi < res; ++zi) guess = fitAt(zi, guess);
  guess = mid;
  for (int zi = middle - 1; zi >= 0; --zi) guess = fitAt(zi, guess);
  return stats;
}

void writeTable(const std::string& path, int res, const std::vector<float>& nodes,
                const std::vector<float>& coefficients) {
  rgb2spec::Header header{};
  std::memcpy(header.magic, rgb2spec::kMagic, sizeof(header.magic));
  header.version = rgb2spec::kVersion;
  header.resolution = static_cast<std::uint32_t>(res);
  // Written aside and renamed, so an interrupted build never leaves a truncated table that
  // make would consider up to date.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(&header), sizeof(header));
    f.write(reinterpret_cast<const char*>(nodes.data()),
            static_cast<std::streamsize>(nodes.size() * sizeof(float)));
    f.write(reinterpret_cast<const char*>(coefficients.data()),
            static_cast<std::streamsize>(coefficients.size() * sizeof(float)));
    if (!f.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <resolution> <output.bin>\n", argv[0]);
    return 2;
  }
  try {
    const int res = std::stoi(argv[1]);
    if (res < 2 || res > 1024) throw std::runtime_error("resolution must be in [2, 1024]");
    const auto start = std::chrono::steady_clock::now();

    const RgbUpsamplingFit fitter(cie1931(), *namedSpectrum("d65"), color::linearSrgbToXyz());
    std::vector<float> nodes(static_cast<size_t>(res));
    for (int i = 0; i < res; ++i) nodes[i] = static_cast<float>(rgb2spec::zNode(i, res));
    std::vector<float> coefficients(rgb2spec::coefficientIndex(3, 0, 0, 0, res));
    std::vector<ColumnStats> stats(static_cast<size_t>(3 * res * res));

    // Columns are independent, so they are the unit of parallelism.
    tbb::parallel_for(tbb::blocked_range<int>(0, 3 * res * res), [&](const auto& range) {
      for (int col = range.begin(); col != range.end(); ++col)
        stats[col] =
            fitColumn(fitter, res, col / (res * res), col % res, (col / res) % res, coefficients);
    });
    writeTable(argv[2], res, nodes, coefficients);

    ColumnStats total;
    for (const ColumnStats& s : stats) {
      total.iterations += s.iterations;
      total.above1e3 += s.above1e3;
      if (s.worstResidual > total.worstResidual) {
        total.worstResidual = s.worstResidual;
        total.worstRgb = s.worstRgb;
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "rgb2spec: %d^3 table in %.1f s, %.2f iterations per fit, worst dE76 %.3g at rgb "
        "(%.4g, %.4g, %.4g), %d fits above 1e-3\n",
        res, seconds, static_cast<double>(total.iterations) / (3.0 * res * res * res),
        total.worstResidual, total.worstRgb.x, total.worstRgb.y, total.worstRgb.z, total.above1e3);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "prisme_rgb2spec_gen: %s\n", e.what());
    return 1;
  }
}
