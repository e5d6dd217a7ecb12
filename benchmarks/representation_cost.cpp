// What each colour representation costs per sample relative to rgb, on every scene of
// scenes/materials/ and on the Cornell box, and how the renderer scales from 1 to 2
// threads. A plain program printing Markdown, not a Google Benchmark: what matters are
// ratios, and on a shared, noisy machine a ratio only means something when both sides are
// measured side by side, interleaved round by round (order rotated each round), and
// summarised by the median of the per-round ratios.
//
//   representation_cost                 full run (about 4 minutes on 2 cores)
//   representation_cost --quick         smoke run (under 30 s)
//   representation_cost --rounds 9      more rounds on a very noisy machine
//   representation_cost --only metals   scenes whose file name contains "metals"
//   representation_cost --no-scaling    skip the 1-vs-2-thread measurement
//
// Always exits 0 on a completed run: a MISS is a finding to report, not a failure.
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bench_support.h"
#include "integrators/render.h"
#include "integrators/scene_geometry.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

using namespace bench;

std::string spread(const std::vector<double>& v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%.2f, %.2f]", minOf(v), maxOf(v));
  return buf;
}

struct Config {
  bool quick = false;
  bool scaling = true;
  int rounds = 5;
  int width = 160;             // scenes keep their aspect ratio
  double renderSeconds = 0.5;  // aimed-for length of one rgb render (spp is calibrated)
  std::string only;            // substring filter on scene file names
};

// Render::time: wall-clock time of the render loop (RenderResult::seconds) and this
// process's CPU time over the same call.
struct Render {
  Span time;
  double rays = 0.0;
  double meanY = 0.0;
};

Render renderOnce(const SceneDescription& scene, const SceneGeometry& geometry,
                  const std::string& repr, int spp, int threads = 0) {
  RenderOptions o;
  o.representation = repr;
  o.spp = spp;
  o.seed = 1;
  o.threads = threads;
  double cpu0 = processCpuSeconds();
  RenderResult r = render(scene, geometry, o);
  Render out;
  out.time = {r.seconds, processCpuSeconds() - cpu0};
  out.rays = double(r.stats.rays());
  out.meanY = r.film.meanXyz().y;
  return out;
}

// spp so that one rgb render lasts about `seconds`; the faster of two trial renders is
// used, since on a shared machine the slow one is the one that lost its core.
int calibrateSpp(const SceneDescription& scene, const SceneGeometry& geometry, double seconds) {
  constexpr int kTrialSpp = 2;
  double best = std::min(renderOnce(scene, geometry, "rgb", kTrialSpp).time.wall,
                         renderOnce(scene, geometry, "rgb", kTrialSpp).time.wall);
  return std::clamp(static_cast<int>(seconds / std::max(best / kTrialSpp, 1e-6) + 0.5), 1, 4096);
}

const std::vector<std::string> kRepresentations = {"rgb", "meyer", "hero:4", "full:5"};
constexpr double kHeroTarget = 1.25, kFullTarget = 2.5;

struct SceneResult {
  std::string name;
  int width = 0, height = 0, spp = 0;
  // Per representation, per round.
  std::vector<std::vector<double>> secondsPerSample, ratio, ratioCpu;
  std::vector<double> raysPerSample, meanY;
};

SceneResult measureScene(const std::string& path, const Config& c) {
  SceneDescription scene = loadScene(path);
  SceneResult r;
  r.name = std::filesystem::relative(path, PRISME_SOURCE_DIR).string();
  const int w0 = scene.camera.width, h0 = scene.camera.height;
  scene.camera.width = c.width;
  scene.camera.height = std::max(1, static_cast<int>(double(c.width) * h0 / w0 + 0.5));
  r.width = scene.camera.width;
  r.height = scene.camera.height;
  SceneGeometry geometry(scene);
  const size_t n = kRepresentations.size();
  // Warm-up: oneTBB workers, first-use tables, the scene's pages.
  for (const std::string& repr : kRepresentations) renderOnce(scene, geometry, repr, 1);
  r.spp = calibrateSpp(scene, geometry, c.renderSeconds);
  const double samples = double(r.width) * r.height * r.spp;
  r.secondsPerSample.assign(n, {});
  r.ratio.assign(n, {});
  r.ratioCpu.assign(n, {});
  r.raysPerSample.assign(n, 0.0);
  r.meanY.assign(n, 0.0);
  for (int round = 0; round < c.rounds; ++round) {
    std::vector<Render> t(n);
    // Rotating the order keeps a slow phase of the machine from always hitting the same
    // representation.
    for (size_t k = 0; k < n; ++k) {
      size_t i = (k + size_t(round)) % n;
      t[i] = renderOnce(scene, geometry, kRepresentations[i], r.spp);
    }
    for (size_t i = 0; i < n; ++i) {
      r.secondsPerSample[i].push_back(t[i].time.wall / samples);
      r.ratio[i].push_back(t[i].time.wall / t[0].time.wall);
      r.ratioCpu[i].push_back(t[i].time.cpu / t[0].time.cpu);
      r.raysPerSample[i] += t[i].rays / samples / c.rounds;
      r.meanY[i] = t[i].meanY;
    }
  }
  return r;
}

struct ScalingRow {
  std::string repr;
  std::vector<double> seconds1, seconds2, speedup, speedupCpu;
};

// The same render at 1 and 2 threads (RenderOptions::threads, a tbb::global_control
// max_allowed_parallelism), interleaved, order alternating by round.
ScalingRow measureScaling(const SceneDescription& scene, const SceneGeometry& geometry,
                          const std::string& repr, int spp, int rounds) {
  ScalingRow row;
  row.repr = repr;
  renderOnce(scene, geometry, repr, 1, 1);
  renderOnce(scene, geometry, repr, 1, 2);
  for (int round = 0; round < rounds; ++round) {
    Render one, two;
    if (round % 2 == 0) {
      one = renderOnce(scene, geometry, repr, spp, 1);
      two = renderOnce(scene, geometry, repr, spp, 2);
    } else {
      two = renderOnce(scene, geometry, repr, spp, 2);
      one = renderOnce(scene, geometry, repr, spp, 1);
    }
    row.seconds1.push_back(one.time.wall);
    row.seconds2.push_back(two.time.wall);
    row.speedup.push_back(one.time.wall / two.time.wall);
    // By CPU time: what the second thread's work cost against the first's, i.e. the
    // overhead of parallel execution itself (cache sharing, scheduling) without the time
    // lost to other jobs; speed-up = 2 t1_cpu / t2_cpu when two threads are fully busy.
    row.speedupCpu.push_back(2.0 * one.time.cpu / two.time.cpu);
  }
  return row;
}

std::vector<std::string> scenePaths(const Config& c) {
  std::vector<std::string> paths;
  const std::string root = PRISME_SOURCE_DIR;
  for (const auto& e : std::filesystem::directory_iterator(root + "/scenes/materials"))
    if (e.path().extension() == ".json") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  paths.insert(paths.begin(), root + "/scenes/cornell_box.json");
  if (!c.only.empty())
    std::erase_if(paths, [&](const std::string& p) {
      return std::filesystem::path(p).filename().string().find(c.only) == std::string::npos;
    });
  return paths;
}

int run(const Config& c) {
  auto start = Clock::now();
  const std::string loadBefore = loadAverage();
  std::vector<std::string> paths = scenePaths(c);
  std::fprintf(stderr, "representation_cost: %s run, %d rounds, %zu scenes\n",
               c.quick ? "quick" : "full", c.rounds, paths.size());
  std::vector<SceneResult> results;
  for (const std::string& p : paths) {
    std::fprintf(stderr, "  %s...\n", std::filesystem::path(p).filename().c_str());
    results.push_back(measureScene(p, c));
  }

  std::vector<ScalingRow> scaling;
  int scalingSpp = 0, scalingW = 0, scalingH = 0;
  std::string scalingLoadBefore, scalingLoadAfter;
  if (c.scaling) {
    scalingLoadBefore = loadAverage();
    std::fprintf(stderr, "  thread scaling (Cornell box)...\n");
    SceneDescription box = loadScene(std::string(PRISME_SOURCE_DIR) + "/scenes/cornell_box.json");
    box.camera.width = box.camera.height = c.quick ? 64 : 192;
    scalingW = box.camera.width;
    scalingH = box.camera.height;
    SceneGeometry geometry(box);
    // One thread's rgb render lasts about twice renderSeconds.
    {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      scalingSpp = calibrateSpp(box, geometry, 2.0 * c.renderSeconds);
    }
    for (const char* repr : {"rgb", "full:5"})
      scaling.push_back(measureScaling(box, geometry, repr, scalingSpp, c.rounds));
    scalingLoadAfter = loadAverage();
  }

  std::printf("## representation_cost (%s run, %s)\n\n", c.quick ? "quick" : "full",
              today().c_str());
  std::printf(
      "Machine: nproc %u, CPU \"%s\"; 1-minute load average %s before the run, %s after. "
      "All cores for the representation table. Medians over %d interleaved rounds, [min, max] "
      "of the per-round ratios in brackets; each ratio is the median of the per-round ratios "
      "of that representation's render time to the rgb render of the same round (same "
      "scene, resolution, spp and seed).\n\n",
      std::thread::hardware_concurrency(), cpuModel().c_str(), loadBefore.c_str(),
      loadAverage().c_str(), c.rounds);

  std::printf("### Time per sample relative to rgb\n\n");
  std::printf(
      "| scene | res, spp | rgb time/sample | meyer | hero:4 | full:5 | hero:4 <= %.2f | "
      "full:5 <= %.2f |\n|---|---|---|---|---|---|---|---|\n",
      kHeroTarget, kFullTarget);
  int misses = 0;
  auto verdict = [&](double ratio, double limit) {
    bool pass = ratio <= limit;
    misses += !pass;
    return std::string(pass ? "met" : "**MISS**");
  };
  for (const SceneResult& r : results) {
    std::string cells[4];
    for (size_t i = 1; i < kRepresentations.size(); ++i)
      cells[i] = "**" + fmt("%.2f", median(r.ratio[i])) + "** " + spread(r.ratio[i]);
    std::printf("| %s | %dx%d, %d | %.3f µs | %s | %s | %s | %s | %s |\n", r.name.c_str(), r.width,
                r.height, r.spp, median(r.secondsPerSample[0]) * 1e6, cells[1].c_str(),
                cells[2].c_str(), cells[3].c_str(),
                verdict(median(r.ratio[2]), kHeroTarget).c_str(),
                verdict(median(r.ratio[3]), kFullTarget).c_str());
  }

  std::printf("\n### Noise checks\n\n");
  std::printf(
      "The same ratios by process CPU time (time lost to other jobs does not enter it), the "
      "\"best rounds\" ratio (fastest round of each side: other jobs only slow rounds down, "
      "so it estimates the idle machine) and rays per sample (equal across representations "
      "up to noise, so a ratio is the cost of the arithmetic, not of different paths).\n\n");
  std::printf(
      "| scene | meyer / hero:4 / full:5 by CPU time | best rounds | rays/sample rgb / "
      "meyer / hero:4 / full:5 |\n|---|---|---|---|\n");
  for (const SceneResult& r : results) {
    auto best = [&](size_t i) {
      return fmt("%.2f", minOf(r.secondsPerSample[i]) / minOf(r.secondsPerSample[0]));
    };
    std::printf("| %s | %.2f / %.2f / %.2f | %s / %s / %s | %.2f / %.2f / %.2f / %.2f |\n",
                r.name.c_str(), median(r.ratioCpu[1]), median(r.ratioCpu[2]), median(r.ratioCpu[3]),
                best(1).c_str(), best(2).c_str(), best(3).c_str(), r.raysPerSample[0],
                r.raysPerSample[1], r.raysPerSample[2], r.raysPerSample[3]);
  }

  if (c.scaling) {
    std::printf("\n### Thread scaling (scenes/cornell_box.json, %dx%d, %d spp)\n\n", scalingW,
                scalingH, scalingSpp);
    std::printf("1-minute load average %s before this part, %s after.\n\n",
                scalingLoadBefore.c_str(), scalingLoadAfter.c_str());
    std::printf(
        "| representation | 1 thread | 2 threads | speed-up | parallel efficiency | "
        "speed-up by CPU time |\n|---|---|---|---|---|---|\n");
    for (const ScalingRow& s : scaling) {
      double sp = median(s.speedup);
      std::printf("| %s | %.3f s | %.3f s | **%.2f** %s | **%.0f %%** | %.2f |\n", s.repr.c_str(),
                  median(s.seconds1), median(s.seconds2), sp, spread(s.speedup).c_str(),
                  100.0 * sp / 2.0, median(s.speedupCpu));
    }
    std::printf(
        "\nSpeed-up = median over rounds of t(1 thread) / t(2 threads), wall clock; parallel "
        "efficiency = speed-up / 2. On a machine whose 2 cores are shared with other jobs, "
        "the second thread competes with them, so the wall-clock figure is a lower bound "
        "of the idle machine's; the CPU-time column (2 t1_cpu / t2_cpu) leaves that out and "
        "shows only the cost of running in parallel (shared caches, scheduling, the tiles "
        "left for the last thread).\n");
  }

  for (const SceneResult& r : results)
    for (size_t i = 0; i < kRepresentations.size(); ++i)
      if (!(r.meanY[i] > 0.0))
        std::printf("\nWARNING: %s rendered black in %s; its figures measure nothing useful.\n",
                    r.name.c_str(), kRepresentations[i].c_str());
  std::printf("\n**Overall: %s.** Total run time %.0f s.\n",
              misses == 0 ? "every target met" : (std::to_string(misses) + " MISS").c_str(),
              secondsSince(start));
  std::fflush(stdout);
  return 0;
}

}  // namespace
}  // namespace prisme

int main(int argc, char** argv) {
  prisme::Config c;
  int rounds = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      c.quick = true;
    } else if (std::strcmp(argv[i], "--no-scaling") == 0) {
      c.scaling = false;
    } else if (std::strcmp(argv[i], "--rounds") == 0 && i + 1 < argc) {
      rounds = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
      c.only = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: %s [--quick] [--rounds N] [--only SUBSTRING] [--no-scaling]\n"
                   "  Each representation's time per sample relative to rgb on every scene of\n"
                   "  scenes/materials/ and the Cornell box, and 1- vs 2-thread scaling.\n"
                   "  Prints a Markdown report; always exits 0 on a completed run.\n",
                   argv[0]);
      return std::strcmp(argv[i], "--help") == 0 ? 0 : 2;
    }
  }
  if (c.quick) {
    c.rounds = 3;
    c.width = 48;
    c.renderSeconds = 0.08;
  }
  if (rounds > 0) c.rounds = rounds;
  try {
    return prisme::run(c);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "representation_cost: %s\n", e.what());
    return 1;
  }
}
