// Renderer throughput against Embree's own ceiling, and the cost of each colour
// representation relative to rgb. Each ray kind is priced by its own raw Embree call on
// rays of that kind: camera and extension rays by rtcIntersect1, shadow rays by
// rtcOccluded1, as the path tracer traces them. A plain program rather than Google Benchmark: what
// matters are ratios of figures measured side by side in one run, and on a shared, noisy
// machine they are only meaningful when the two sides are interleaved round by round and
// summarised by the median of the per-round ratios.
//
//   render_throughput           full run (< 3 min on 2 cores)
//   render_throughput --quick   smoke run (< 20 s)
//   render_throughput --only box|mesh   one scene's renderer / raw ratio alone
//
// Always exits 0: a MISS is a finding to report, not a failure.
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bench_support.h"
#include "core/frame.h"
#include "core/rng.h"
#include "core/warp.h"
#include "geometry/ray_offset.h"
#include "geometry/shapes.h"
#include "integrators/render.h"
#include "integrators/scene_geometry.h"
#include "scene/camera.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

using namespace bench;

struct Config {
  bool quick = false;
  std::string only;  // "box" or "mesh": that scene's throughput alone, no other table
  int rounds = 5;
  int width = 256, height = 256;
  double renderSeconds = 1.5;  // aimed-for length of one rgb render (spp is calibrated)
  double rawSeconds = 0.3;     // aimed-for length of one raw Embree measurement
  int meshTriangles = 1'000'000;
  size_t rawRays = 1u << 20;  // precomputed rays per kind
};

std::string mrays(double raysPerSecond) {
  return fmt("%.1f", raysPerSecond * 1e-6) + " M rays/s";
}

// --- scenes -------------------------------------------------------------------------------

SceneDescription cornellBox(const Config& c) {
  SceneDescription s = loadScene(std::string(PRISME_SOURCE_DIR) + "/scenes/cornell_box.json");
  s.camera.width = c.width;
  s.camera.height = c.height;
  return s;
}

// A heavy mesh in an open scene, so traversal depth (not shading) dominates the camera
// rays and most secondary rays leave the scene -- the opposite mix to the closed box.
SceneDescription meshScene(const Config& c) {
  SceneDescription s;
  s.file = "<uv sphere>";
  s.camera.position = Vec3(0.0f, 1.6f, -3.2f);
  s.camera.lookAt = Vec3(0.0f, 0.8f, 0.0f);
  s.camera.verticalFovDegrees = 45.0f;
  s.camera.width = c.width;
  s.camera.height = c.height;
  MaterialDescription m;
  m.name = "grey";
  m.kd = std::make_shared<ConstantCurve>(0.5);
  s.materials.push_back(m);

  ShapeDescription sphere;
  sphere.mesh = makeUvSphere(Vec3(0.0f, 1.0f, 0.0f), 1.0f, c.meshTriangles);
  sphere.material = 0;
  s.shapes.push_back(std::move(sphere));

  ShapeDescription ground;
  ground.mesh = makeQuad(Vec3(-10, 0, -10), Vec3(-10, 0, 10), Vec3(10, 0, 10), Vec3(10, 0, -10));
  ground.material = 0;
  s.shapes.push_back(std::move(ground));

  // Area light rather than a point light, so that shadow rays end on an emitter shape as
  // they do in the Cornell box. The winding makes its one emitting side face down.
  ShapeDescription light;
  light.mesh = makeQuad(Vec3(1.5f, 4, -1.5f), Vec3(1.5f, 4, 0.5f), Vec3(-0.5f, 4, 0.5f),
                        Vec3(-0.5f, 4, -1.5f));
  light.emission = EmissionDescription{std::make_shared<ConstantCurve>(10.0), false};
  s.shapes.push_back(std::move(light));
  s.render.representation = "rgb";
  return s;
}

// --- raw Embree -----------------------------------------------------------------------------

struct RawRay {
  Vec3 origin;
  float tMax;
  Vec3 direction;
};

struct RawRays {
  std::vector<RawRay> camera, secondary, shadow;
  // The same camera rays ordered as the renderer traces them in packets: per tile row and
  // sample, 8 neighbouring pixels after another.
  std::vector<RawRay> cameraPackets;
};

RawRay toRaw(const Ray& r) {
  return {r.origin, r.tMax, r.direction};
}

// The rays are made through the renderer's own camera and intersection code, in the
// renderer's order (16x16 tiles, all samples of a pixel in a row), so coherence matches.
RawRays makeRawRays(const SceneDescription& scene, const SceneGeometry& geometry, size_t count) {
  RawRays out;
  Camera camera(scene.camera);
  const int w = camera.width(), h = camera.height();
  const int spp = static_cast<int>(std::max<size_t>(1, count / (size_t(w) * h)));
  constexpr int kTile = 16;
  for (int ty = 0; ty < h; ty += kTile)
    for (int tx = 0; tx < w; tx += kTile)
      for (int y = ty; y < std::min(h, ty + kTile); ++y)
        for (int x = tx; x < std::min(w, tx + kTile); ++x)
          for (int s = 0; s < spp; ++s) {
            Rng rng(hashMix(7, uint64_t(y) * w + x, s), 1);
            out.camera.push_back(
                toRaw(camera.generateRay(x + rng.nextFloat(), y + rng.nextFloat())));
          }

  for (int ty = 0; ty < h; ty += kTile)
    for (int tx = 0; tx < w; tx += kTile)
      for (int y = ty; y < std::min(h, ty + kTile); ++y)
        for (int s = 0; s < spp; ++s)
          for (int x = tx; x < std::min(w, tx + kTile); ++x) {
            Rng rng(hashMix(7, uint64_t(y) * w + x, s), 1);
            out.cameraPackets.push_back(
                toRaw(camera.generateRay(x + rng.nextFloat(), y + rng.nextFloat())));
          }

  std::vector<const ShapeSampler*> emitters;
  for (const auto& e : geometry.emitterSamplers)
    if (e) emitters.push_back(e.get());

  // Secondary rays from the first hits, cycling over them until there are as many as
  // camera rays (an open scene loses the camera rays that miss).
  Rng rng(12345, 2);
  for (int pass = 0; out.secondary.size() < out.camera.size() && pass < 64; ++pass)
    for (const RawRay& cr : out.camera) {
      if (out.secondary.size() >= out.camera.size()) break;
      Ray ray{cr.origin, cr.direction};
      Hit hit;
      if (!geometry.embree.intersect(ray, hit)) continue;
      SurfaceInteraction si = geometry.embree.interaction(ray, hit);
      if (scene.shapes[si.shapeId].material < 0) continue;  // emitter only: path ends there
      Vec3 ng = si.ngFacing(-ray.direction);
      Frame frame(ng);
      Vec3 wi =
          frame.toWorld(warp::squareToCosineHemisphere(Vec2(rng.nextFloat(), rng.nextFloat())));
      if (!(glm::dot(wi, ng) > 0.0f)) continue;
      out.secondary.push_back(toRaw(spawnRay(si.p, ng, si.pError, wi)));

      // Shadow ray as PathTracer::unoccluded builds it, towards a point on an emitter.
      if (emitters.empty()) continue;
      const ShapeSampler& e =
          *emitters[std::min(emitters.size() - 1, size_t(rng.nextFloat() * emitters.size()))];
      ShapeSample ls = e.sample(Vec2(rng.nextFloat(), rng.nextFloat()), rng.nextFloat());
      Vec3 toLight = ls.p - si.p;
      float dist = glm::length(toLight);
      if (!(dist > 0.0f)) continue;
      Vec3 lwi = toLight / dist;
      if (!(glm::dot(lwi, ng) > 0.0f)) continue;  // the renderer skips these (f = 0)
      Ray shadow;
      shadow.origin = offsetRayOrigin(si.p, ng, lwi, si.pError);
      Vec3 target = offsetRayOrigin(ls.p, ls.n, -lwi, ls.pError);
      Vec3 d = target - shadow.origin;
      float len = glm::length(d);
      if (!(len > 0.0f)) continue;
      shadow.direction = d / len;
      shadow.tMax = len * (1.0f - 1e-4f);
      out.shadow.push_back(toRaw(shadow));
    }
  return out;
}

// One parallel pass of rtcIntersect1 (or rtcOccluded1) over `rays`, `repeat` times, on
// the default oneTBB arena -- the same threads the renderer's parallel_for uses.
// The hit count goes to a sink so that nothing can be optimised away.
std::atomic<uint64_t> g_sink{0};

Span timeRaw(RTCScene scene, const std::vector<RawRay>& rays, bool occlusion, int repeat) {
  return timed([&] {
    for (int r = 0; r < repeat; ++r)
      tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 1024),
                        [&](const tbb::blocked_range<size_t>& range) {
                          RTCIntersectContext context;
                          rtcInitIntersectContext(&context);
                          uint64_t hits = 0;
                          for (size_t i = range.begin(); i < range.end(); ++i) {
                            const RawRay& rr = rays[i];
                            RTCRayHit rh;
                            rh.ray.org_x = rr.origin.x;
                            rh.ray.org_y = rr.origin.y;
                            rh.ray.org_z = rr.origin.z;
                            rh.ray.tnear = 0.0f;
                            rh.ray.dir_x = rr.direction.x;
                            rh.ray.dir_y = rr.direction.y;
                            rh.ray.dir_z = rr.direction.z;
                            rh.ray.time = 0.0f;
                            rh.ray.tfar = rr.tMax;
                            rh.ray.mask = ~0u;
                            rh.ray.id = 0;
                            rh.ray.flags = 0;
                            if (occlusion) {
                              rtcOccluded1(scene, &context, &rh.ray);
                              hits += rh.ray.tfar < 0.0f;
                            } else {
                              rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                              rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
                              rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                              rtcIntersect1(scene, &context, &rh);
                              hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
                            }
                          }
                          g_sink.fetch_add(hits, std::memory_order_relaxed);
                        });
  });
}

// The same for rtcIntersect8 (rtcOccluded8) over consecutive groups of 8 rays (the
// renderer's camera packets; image widths here are multiples of 8, so no group spans two
// rows).
Span timeRawPackets(RTCScene scene, const std::vector<RawRay>& rays, int repeat,
                    bool occlusion = false, bool coherent = true) {
  return timed([&] {
    for (int r = 0; r < repeat; ++r)
      tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size() / 8, 128),
                        [&](const tbb::blocked_range<size_t>& range) {
                          RTCIntersectContext context;
                          rtcInitIntersectContext(&context);
                          context.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT
                                                   : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
                          uint64_t hits = 0;
                          for (size_t b = range.begin(); b < range.end(); ++b) {
                            alignas(32) RTCRayHit8 rh;
                            alignas(32) int valid[8];
                            for (int i = 0; i < 8; ++i) {
                              const RawRay& rr = rays[b * 8 + i];
                              valid[i] = -1;
                              rh.ray.org_x[i] = rr.origin.x;
                              rh.ray.org_y[i] = rr.origin.y;
                              rh.ray.org_z[i] = rr.origin.z;
                              rh.ray.tnear[i] = 0.0f;
                              rh.ray.dir_x[i] = rr.direction.x;
                              rh.ray.dir_y[i] = rr.direction.y;
                              rh.ray.dir_z[i] = rr.direction.z;
                              rh.ray.time[i] = 0.0f;
                              rh.ray.tfar[i] = rr.tMax;
                              rh.ray.mask[i] = ~0u;
                              rh.ray.id[i] = 0;
                              rh.ray.flags[i] = 0;
                              rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
                              rh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
                              rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
                            }
                            if (occlusion) {
                              rtcOccluded8(valid, scene, &context, &rh.ray);
                              for (int i = 0; i < 8; ++i) hits += rh.ray.tfar[i] < 0.0f;
                            } else {
                              rtcIntersect8(valid, scene, &context, &rh);
                              for (int i = 0; i < 8; ++i)
                                hits += rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
                            }
                          }
                          g_sink.fetch_add(hits, std::memory_order_relaxed);
                        });
  });
}

// Enough passes over the ray set that one measurement lasts about `seconds`.
int calibrateRepeat(RTCScene scene, const std::vector<RawRay>& rays, bool occlusion,
                    double seconds) {
  if (rays.empty()) return 0;
  double one = timeRaw(scene, rays, occlusion, 1).wall;
  return std::max(1, static_cast<int>(seconds / std::max(one, 1e-6) + 0.5));
}

// Rays per second of one raw measurement, by wall-clock and by CPU time.
struct Rate {
  double wall = 0.0, cpu = 0.0;
};

Rate rawRate(RTCScene scene, const std::vector<RawRay>& rays, bool occlusion, int repeat) {
  Span t = timeRaw(scene, rays, occlusion, repeat);
  double n = double(rays.size()) * repeat;
  return {n / t.wall, n / t.cpu};
}

// --- measurements ---------------------------------------------------------------------------

struct Render {
  RenderResult result;
  Span time;  // wall = RenderResult::seconds (the render loop only)
};

// The sampler of every render (--sampler; the default is the renderer's, sobol).
SamplerKind gSampler = SamplerKind::Sobol;

Render renderOnce(const SceneDescription& scene, const SceneGeometry& geometry,
                  const std::string& repr, int spp, SamplerKind sampler = gSampler) {
  RenderOptions o;
  o.sampler = sampler;
  o.representation = repr;
  o.spp = spp;
  o.seed = 1;
  Render r;
  r.time = timed([&] { r.result = render(scene, geometry, o); });
  r.time.wall = r.result.seconds;
  return r;
}

// spp so that one rgb render lasts about `seconds`. A warm-up render first starts the
// oneTBB workers and faults the scene in; the faster of two trial renders is used, since
// on a shared machine the slow one is the one that lost its core.
int calibrateSpp(const SceneDescription& scene, const SceneGeometry& geometry, double seconds) {
  renderOnce(scene, geometry, "rgb", 1);
  constexpr int kTrialSpp = 4;
  double best = std::min(renderOnce(scene, geometry, "rgb", kTrialSpp).result.seconds,
                         renderOnce(scene, geometry, "rgb", kTrialSpp).result.seconds);
  double perSpp = best / kTrialSpp;
  return std::clamp(static_cast<int>(seconds / std::max(perSpp, 1e-6) + 0.5), 1, 1024);
}

struct ThroughputResult {
  std::string scene;
  size_t triangles = 0;
  int spp = 0;
  double buildSeconds = 0.0;
  double raysPerSample = 0.0;
  double cameraRays = 0, extensionRays = 0, shadowRays = 0;  // per render
  double cameraShare = 0, extensionShare = 0, shadowShare = 0;
  // Per round: renderer rays/s and render time; raw rate of each kind; the time raw Embree
  // needs for the render's own rays, each kind at its own rate, and the same mix priced as
  // in earlier reports (shadow rays at the rtcIntersect1 rate of cosine rays).
  std::vector<double> renderer, rendererSeconds, rawCamera, rawCameraPackets, rawSecondary,
      rawShadow, rawSecondaryPackets, rawShadowPackets;
  std::vector<double> rawSeconds, rawMix, ratio, ratioCpu, ratioIntersectOnly, ratioPacketBound;
  double meanY = 0.0;
};

ThroughputResult measureThroughput(const std::string& name, const SceneDescription& scene,
                                   const Config& c) {
  ThroughputResult t;
  t.scene = name;
  for (const ShapeDescription& s : scene.shapes) t.triangles += s.mesh.triangleCount();
  auto buildStart = Clock::now();
  SceneGeometry geometry(scene);
  t.buildSeconds = secondsSince(buildStart);
  RTCScene handle = geometry.embree.handle();

  t.spp = calibrateSpp(scene, geometry, c.renderSeconds);
  RawRays rays = makeRawRays(scene, geometry, c.rawRays);
  int repCamera = calibrateRepeat(handle, rays.camera, false, c.rawSeconds);
  int repSecondary = calibrateRepeat(handle, rays.secondary, false, c.rawSeconds);
  int repShadow = calibrateRepeat(handle, rays.shadow, true, c.rawSeconds);

  for (int round = 0; round < c.rounds; ++round) {
    Render r = renderOnce(scene, geometry, "rgb", t.spp);
    Rate rc = rawRate(handle, rays.camera, false, repCamera);
    {
      Span tp = timeRawPackets(handle, rays.cameraPackets, repCamera);
      t.rawCameraPackets.push_back(double(rays.cameraPackets.size() / 8 * 8) * repCamera / tp.wall);
    }
    Rate rs = rawRate(handle, rays.secondary, false, repSecondary);
    // What tracing side by side would buy: the same extension and shadow rays in packets of
    // 8 consecutive rays (neighbouring pixels' paths), as a wavefront renderer would send them
    // (context; the renderer traces them one at a time).
    const double extPackets =
        double(rays.secondary.size() / 8 * 8) * repSecondary /
        timeRawPackets(handle, rays.secondary, repSecondary, false, false).wall;
    t.rawSecondaryPackets.push_back(extPackets);
    double shadowPackets = 0.0;
    if (!rays.shadow.empty()) {
      shadowPackets = double(rays.shadow.size() / 8 * 8) * repShadow /
                      timeRawPackets(handle, rays.shadow, repShadow, true, false).wall;
      t.rawShadowPackets.push_back(shadowPackets);
    }
    Rate rsh = rays.shadow.empty() ? rs : rawRate(handle, rays.shadow, true, repShadow);
    const PathStats& st = r.result.stats;
    double total = double(st.rays());
    t.cameraRays = double(st.cameraRays);
    t.extensionRays = double(st.extensionRays);
    t.shadowRays = double(st.shadowRays);
    t.cameraShare = t.cameraRays / total;
    t.extensionShare = t.extensionRays / total;
    t.shadowShare = t.shadowRays / total;
    t.raysPerSample = total / (double(scene.camera.width) * scene.camera.height * t.spp);
    // The time bare Embree needs for the rays this render traced, each kind priced by its
    // own call: camera and extension rays by rtcIntersect1, shadow rays by rtcOccluded1
    // (what PathTracer::unoccluded calls). The ratio is that time over the render's time.
    auto rawTime = [&](double cam, double ext, double shadow) {
      return t.cameraRays / cam + t.extensionRays / ext + t.shadowRays / shadow;
    };
    double rawWall = rawTime(rc.wall, rs.wall, rsh.wall);
    t.renderer.push_back(total / r.time.wall);
    t.rendererSeconds.push_back(r.time.wall);
    t.rawCamera.push_back(rc.wall);
    t.rawSecondary.push_back(rs.wall);
    t.rawShadow.push_back(rsh.wall);
    t.rawSeconds.push_back(rawWall);
    t.rawMix.push_back(total / rawWall);
    t.ratio.push_back(rawWall / r.time.wall);
    t.ratioCpu.push_back(rawTime(rc.cpu, rs.cpu, rsh.cpu) / r.time.cpu);
    t.ratioIntersectOnly.push_back(rawTime(rc.wall, rs.wall, rs.wall) / r.time.wall);
    // The most tracing side by side could give: the render minus what its extension and
    // shadow rays would save in full packets of 8, with no bookkeeping of its own.
    const double saved =
        t.extensionRays / rs.wall - t.extensionRays / extPackets +
        (rays.shadow.empty() ? 0.0 : t.shadowRays / rsh.wall - t.shadowRays / shadowPackets);
    t.ratioPacketBound.push_back(rawWall / (r.time.wall - saved));
    t.meanY = r.result.film.meanXyz().y;
  }
  return t;
}

struct ReprResult {
  std::string name;
  std::vector<double> secondsPerSample, ratio, ratioCpu;
  double raysPerSample = 0.0;
};

std::vector<ReprResult> measureRepresentations(const SceneDescription& scene, int spp,
                                               const Config& c) {
  const std::vector<std::string> names = {"rgb", "meyer", "hero:4", "full:5", "full:10", "hero:1"};
  SceneGeometry geometry(scene);
  const double samples = double(scene.camera.width) * scene.camera.height * spp;
  std::vector<ReprResult> out(names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    out[i].name = names[i];
    renderOnce(scene, geometry, names[i], 1);  // warm-up: first-use tables, caches
  }
  std::vector<double> rays(names.size(), 0.0);
  for (int round = 0; round < c.rounds; ++round) {
    std::vector<Span> time(names.size());
    // Rotating the order keeps a slow phase of the machine from always hitting the same
    // representation.
    for (size_t k = 0; k < names.size(); ++k) {
      size_t i = (k + round) % names.size();
      Render r = renderOnce(scene, geometry, names[i], spp);
      time[i] = r.time;
      rays[i] += double(r.result.stats.rays()) / samples;
    }
    for (size_t i = 0; i < names.size(); ++i) {
      out[i].secondsPerSample.push_back(time[i].wall / samples);
      out[i].ratio.push_back(time[i].wall / time[0].wall);
      out[i].ratioCpu.push_back(time[i].cpu / time[0].cpu);
    }
  }
  for (size_t i = 0; i < names.size(); ++i) out[i].raysPerSample = rays[i] / c.rounds;
  return out;
}

// What the Sobol sampler's numbers cost against independent ones: the same renders with
// each, interleaved (order alternated by round); per-round ratios of time per sample.
struct SamplerCost {
  std::string repr;
  std::vector<double> ratio;  // sobol time / independent time
};

std::vector<SamplerCost> measureSamplerCost(const SceneDescription& scene, int spp,
                                            const Config& c) {
  SceneGeometry geometry(scene);
  std::vector<SamplerCost> out;
  for (const char* repr : {"rgb", "hero:4", "full:5"}) {
    SamplerCost cost{repr, {}};
    renderOnce(scene, geometry, repr, 1, SamplerKind::Sobol);
    renderOnce(scene, geometry, repr, 1, SamplerKind::Independent);
    for (int round = 0; round < c.rounds; ++round) {
      double t[2];
      for (int k = 0; k < 2; ++k) {
        int i = (k + round) % 2;
        t[i] = renderOnce(scene, geometry, repr, spp,
                          i == 0 ? SamplerKind::Sobol : SamplerKind::Independent)
                   .time.wall;
      }
      cost.ratio.push_back(t[0] / t[1]);
    }
    out.push_back(cost);
  }
  return out;
}

// --- report ---------------------------------------------------------------------------------

std::string verdict(bool pass) {
  return pass ? "PASS" : "**MISS**";
}

std::string spread(const std::vector<double>& v, const char* format, double scale = 1.0) {
  // Built with snprintf: GCC 12 flags "[" + std::string with a false -Wrestrict.
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%s, %s]", fmt(format, minOf(v) * scale).c_str(),
                fmt(format, maxOf(v) * scale).c_str());
  return buf;
}

int run(const Config& c) {
  auto start = Clock::now();
  const std::string loadBefore = loadAverage();
  const int threads = tbb::this_task_arena::max_concurrency();
  std::fprintf(stderr, "render_throughput: %s run, %d rounds, %d threads\n",
               c.quick ? "quick" : "full", c.rounds, threads);

  SceneDescription cornell = cornellBox(c);
  if (!c.only.empty()) {
    const bool box = c.only == "box";
    ThroughputResult t = box ? measureThroughput("Cornell box", cornell, c)
                             : measureThroughput("UV sphere", meshScene(c), c);
    std::printf("%s: renderer / raw %.3f %s (target %.1f), %d rounds\n", t.scene.c_str(),
                median(t.ratio), spread(t.ratio, "%.3f").c_str(), box ? 0.6 : 0.7, c.rounds);
    return 0;
  }
  std::fprintf(stderr, "  Cornell box throughput...\n");
  ThroughputResult tc = measureThroughput("Cornell box", cornell, c);
  std::fprintf(stderr, "  mesh throughput (%d-triangle UV sphere)...\n", c.meshTriangles);
  ThroughputResult tm = measureThroughput("UV sphere", meshScene(c), c);
  std::fprintf(stderr, "  representations...\n");
  // rgb a little shorter than in the throughput run, since full:5 takes ~2.5x as long.
  const int reprSpp = std::max(1, static_cast<int>(tc.spp * 0.7 + 0.5));
  std::vector<ReprResult> reprs = measureRepresentations(cornell, reprSpp, c);
  std::fprintf(stderr, "  samplers...\n");
  std::vector<SamplerCost> samplerCost = measureSamplerCost(cornell, reprSpp, c);

  std::printf("## render_throughput (%s run, %s)\n\n", c.quick ? "quick" : "full", today().c_str());
  std::printf(
      "Machine: nproc %u, CPU \"%s\"; oneTBB threads: %d (renderer and raw Embree "
      "alike); Embree %d.%d.%d; sampler %s; 1-minute load average %s before the run, %s "
      "after.\n",
      std::thread::hardware_concurrency(), cpuModel().c_str(), threads, RTC_VERSION_MAJOR,
      RTC_VERSION_MINOR, RTC_VERSION_PATCH, std::string(samplerName(gSampler)).c_str(),
      loadBefore.c_str(), loadAverage().c_str());
  std::printf(
      "Medians over %d interleaved rounds, [min, max] of the rounds in brackets. "
      "Ratios are medians of the per-round ratios.\n\n",
      c.rounds);

  bool allPass = true;
  const ThroughputResult* ts[] = {&tc, &tm};
  std::printf("### Renderer vs raw Embree, rgb\n\n");
  std::printf("| | %s | %s (+ ground, quad light) |\n|---|---|---|\n", tc.scene.c_str(),
              tm.scene.c_str());
  auto row = [&](const char* label, auto&& cell) {
    std::printf("| %s | %s | %s |\n", label, cell(tc).c_str(), cell(tm).c_str());
  };
  row("triangles", [](const ThroughputResult& t) { return std::to_string(t.triangles); });
  row("BVH build (SceneGeometry)",
      [](const ThroughputResult& t) { return fmt("%.2f s", t.buildSeconds); });
  row("resolution, spp", [&](const ThroughputResult& t) {
    return std::to_string(c.width) + "x" + std::to_string(c.height) + ", " + std::to_string(t.spp);
  });
  row("rays/sample (camera / extension / shadow)", [](const ThroughputResult& t) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.2f (%.0f%% / %.0f%% / %.0f%%)", t.raysPerSample,
                  100 * t.cameraShare, 100 * t.extensionShare, 100 * t.shadowShare);
    return std::string(buf);
  });
  row("rays per render (camera / extension / shadow)", [](const ThroughputResult& t) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.2f M / %.2f M / %.2f M", t.cameraRays * 1e-6,
                  t.extensionRays * 1e-6, t.shadowRays * 1e-6);
    return std::string(buf);
  });
  row("raw rtcIntersect1, camera rays",
      [](const ThroughputResult& t) { return mrays(median(t.rawCamera)); });
  row("raw rtcIntersect8, the same camera rays in packets of 8 pixels of a row, as the "
      "renderer traces them (context)",
      [](const ThroughputResult& t) { return mrays(median(t.rawCameraPackets)); });
  row("raw rtcIntersect1, extension rays (cosine rays from first hits)",
      [](const ThroughputResult& t) { return mrays(median(t.rawSecondary)); });
  row("raw rtcOccluded1, shadow rays to the light",
      [](const ThroughputResult& t) { return mrays(median(t.rawShadow)); });
  row("raw rtcIntersect8, the same extension rays in packets of 8 (context: what a wavefront "
      "could gain)",
      [](const ThroughputResult& t) { return mrays(median(t.rawSecondaryPackets)); });
  row("raw rtcOccluded8, the same shadow rays in packets of 8 (context)",
      [](const ThroughputResult& t) {
        return t.rawShadowPackets.empty() ? std::string("-") : mrays(median(t.rawShadowPackets));
      });
  row("renderer rays/s", [](const ThroughputResult& t) {
    return mrays(median(t.renderer)) + " " + spread(t.renderer, "%.1f", 1e-6);
  });
  row("raw Embree rays/s for the same rays, each kind at its own rate",
      [](const ThroughputResult& t) {
        return mrays(median(t.rawMix)) + " " + spread(t.rawMix, "%.1f", 1e-6);
      });
  row("render time / raw Embree time for its rays", [](const ThroughputResult& t) {
    return fmt("%.2f s", median(t.rendererSeconds)) + " / " + fmt("%.2f s", median(t.rawSeconds));
  });
  // The targets: 0.6 on the Cornell box, where Embree is cheap and the renderer's own work
  // dominates; 0.7 on the mesh, where traversal dominates.
  const auto ratioTarget = [&](const ThroughputResult& t) { return &t == &tc ? 0.6 : 0.7; };
  row("**renderer / raw** = raw Embree time / render time (target >= 0.6 box, >= 0.7 mesh)",
      [&](const ThroughputResult& t) {
        bool pass = median(t.ratio) >= ratioTarget(t);
        allPass &= pass;
        return "**" + fmt("%.2f", median(t.ratio)) + "** " + spread(t.ratio, "%.2f") + " " +
               verdict(pass);
      });
  row("same ratio by process CPU time (noise check)", [](const ThroughputResult& t) {
    return fmt("%.2f", median(t.ratioCpu)) + " " + spread(t.ratioCpu, "%.2f");
  });
  // Other jobs only ever slow a round down, so the fastest rounds of each side are the
  // closest to what an idle machine would show.
  row("best rounds: fastest raw / fastest render (context)", [](const ThroughputResult& t) {
    return fmt("%.2f", minOf(t.rawSeconds) / minOf(t.rendererSeconds));
  });
  row("earlier definition, shadow rays at the rtcIntersect1 rate (context)",
      [](const ThroughputResult& t) { return fmt("%.2f", median(t.ratioIntersectOnly)); });
  row("bound on a wavefront: the ratio with the render's extension and shadow rays at their "
      "packet rates above, for free (context)",
      [](const ThroughputResult& t) { return fmt("%.2f", median(t.ratioPacketBound)); });
  std::printf(
      "\nRaw rays are precomputed through the same prisme::Camera and from the "
      "renderer's own first hits; only the parallel rtcIntersect1 / rtcOccluded1 loops are "
      "timed. The ratio is the time bare Embree needs for the rays one render traced "
      "(camera and extension rays at their rtcIntersect1 rates, shadow rays at the "
      "rtcOccluded1 rate) divided by that render's time: 1 would mean the renderer spends "
      "nothing outside Embree.\n\n");

  std::printf("### Time per sample relative to rgb (Cornell box, %dx%d, %d spp)\n\n", c.width,
              c.height, reprSpp);
  std::printf(
      "| representation | time/sample | ratio to rgb | by CPU time | best rounds |"
      " rays/sample | target | result |\n|---|---|---|---|---|---|---|---|\n");
  for (const ReprResult& r : reprs) {
    double ratio = median(r.ratio);
    std::string target = "-", result = r.name == "rgb" ? "(reference)" : "(context)";
    if (r.name == "hero:4" || r.name == "full:5") {
      double limit = r.name == "hero:4" ? 1.25 : 2.5;
      target = "<= " + fmt("%.2f", limit);
      bool pass = ratio <= limit;
      allPass &= pass;
      result = verdict(pass);
    }
    double best = minOf(r.secondsPerSample) / minOf(reprs[0].secondsPerSample);
    std::printf("| %s | %.3f µs | **%.2f** %s | %.2f | %.2f | %.2f | %s | %s |\n", r.name.c_str(),
                median(r.secondsPerSample) * 1e6, ratio, spread(r.ratio, "%.2f").c_str(),
                median(r.ratioCpu), best, r.raysPerSample, target.c_str(), result.c_str());
  }
  std::printf(
      "\nThe verdicts use the medians. \"Best rounds\" divides the fastest round of each "
      "side: other jobs only slow rounds down, so it estimates the idle-machine figure; a "
      "large gap to the median means the run was disturbed.\n");
  std::printf(
      "\n### What the Sobol sampler costs in time (Cornell box, %d spp)\n\n"
      "| representation | sobol / independent time per sample |\n|---|---|\n",
      reprSpp);
  for (const SamplerCost& s : samplerCost)
    std::printf("| %s | **%.2f** %s |\n", s.repr.c_str(), median(s.ratio),
                spread(s.ratio, "%.2f").c_str());
  std::printf(
      "\nThe same renders with each sampler, interleaved; its error per sample: "
      "benchmarks/sampler_convergence.sh.\n");
  std::printf("\n**Overall: %s.** Total run time %.0f s.\n",
              allPass ? "every target PASS" : "MISS on at least one target", secondsSince(start));
  // A black image would mean a broken scene, and figures that measure nothing useful.
  for (const ThroughputResult* t : ts)
    if (!(t->meanY > 0.0))
      std::printf("\nWARNING: the %s rendered black; its figures are meaningless.\n",
                  t->scene.c_str());
  std::fflush(stdout);
  return 0;
}

}  // namespace
}  // namespace prisme

int main(int argc, char** argv) {
  bool quick = false;
  int rounds = 0;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--rounds") == 0 && i + 1 < argc) {
      rounds = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc &&
               (std::strcmp(argv[i + 1], "box") == 0 || std::strcmp(argv[i + 1], "mesh") == 0)) {
      only = argv[++i];
    } else if (std::strcmp(argv[i], "--sampler") == 0 && i + 1 < argc &&
               prisme::parseSamplerKind(argv[i + 1])) {
      prisme::gSampler = *prisme::parseSamplerKind(argv[++i]);
    } else {
      std::fprintf(
          stderr,
          "usage: %s [--quick] [--rounds N] [--sampler sobol|independent] [--only box|mesh]\n"
          "  Renderer rays/s against raw Embree, and each representation's time per\n"
          "  sample relative to rgb. Prints a Markdown table; always exits 0.\n"
          "  --only: one scene's renderer / raw ratio, on one line.\n",
          argv[0]);
      return std::strcmp(argv[i], "--help") == 0 ? 0 : 2;
    }
  }
  prisme::Config c;
  if (quick) {
    // Small enough to finish in seconds, large enough to exercise every code path
    // (including the 1M-triangle BVH build, the one fixed cost that does not shrink).
    c.quick = true;
    c.rounds = 3;
    c.width = c.height = 64;
    c.renderSeconds = 0.15;
    c.rawSeconds = 0.05;
    c.rawRays = 1u << 16;
  }
  if (rounds > 0) c.rounds = rounds;
  c.only = only;
  try {
    return prisme::run(c);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_throughput: %s\n", e.what());
    return 1;
  }
}
