// Scene loading time against input size: a scene of 60,000 materials and shapes against one
// of 6,000, timed side by side in interleaved rounds (the per-round ratio's median; linear
// loading gives about 10, a quadratic lookup 100). A plain program, not a Google
// Benchmark: the ratio is what matters, and on a shared machine a ratio is only meaningful
// when both sides are measured together. (The triangulation of large OBJ faces is checked
// by counting its work, in tests/geometry/polygon_triangulation_test.cpp.)
//
//   ./build/input_scaling [--rounds N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "scene/scene_loader.h"

namespace {

std::string sceneOf(int n) {
  std::ostringstream s;
  s << R"({"camera": {"fov": 40}, "materials": {)";
  for (int i = 0; i < n; ++i)
    s << (i ? ", " : "") << "\"m" << i << R"(": {"type": "lambert", "kd": 0.5})";
  s << "}, \"shapes\": [";
  for (int i = 0; i < n; ++i)
    s << (i ? ", " : "") << R"({"type": "sphere", "radius": 1, "material": "m)" << i << "\"}";
  s << "]}";
  return s.str();
}

double secondsToParse(const std::string& text) {
  auto start = std::chrono::steady_clock::now();
  prisme::parseScene(text, std::string(PRISME_SOURCE_DIR) + "/scenes/tests/inline.json");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 5;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--rounds") == 0 && i + 1 < argc) {
      rounds = std::max(1, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: input_scaling [--rounds N]\n");
      return 2;
    }
  }
  const std::string small = sceneOf(6000), large = sceneOf(60000);
  std::vector<double> ratios, tSmall, tLarge;
  for (int r = 0; r < rounds; ++r) {
    double a = secondsToParse(small), b = secondsToParse(large);
    tSmall.push_back(a);
    tLarge.push_back(b);
    ratios.push_back(b / a);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double ratio = median(ratios);
  std::printf("| scene | materials and shapes | load time (median of %d) |\n", rounds);
  std::printf("|---|---:|---:|\n");
  std::printf("| small | 6,000 | %.1f ms |\n", 1e3 * median(tSmall));
  std::printf("| large | 60,000 | %.1f ms |\n", 1e3 * median(tLarge));
  std::printf("\nlarge / small: %.1f (linear ~10, quadratic ~100; bound 30): %s\n", ratio,
              ratio <= 30.0 ? "linear" : "MISS");
  return 0;
}
