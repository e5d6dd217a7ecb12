#pragma once
// `prisme compare`: renders a scene once per representation, and a reference, and
// measures what each representation's accuracy costs in time.
//
// Every representation is rendered progressively as two independent halves (seeds base and
// base + 1: the same seeds for every representation; the reference gets disjoint ones),
// each continued sample range by sample range: 1 + 0, 1 + 1, 2 + 2, 4 + 4, ... samples per
// pixel. Each level of the sweep (2^k spp in all) gets its time, its error and the
// noise/bias split of error_split.h at no extra rendering cost, and each half is one
// stratified sample set of the sampler, as a render of that many samples would be.
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/error_split.h"
#include "analysis/lab_white.h"

namespace prisme::analysis {

struct CompareOptions {
  std::vector<std::string> scenes;
  std::vector<std::string> representations{"rgb", "meyer", "hero:4", "full:10", "full:5"};
  // The CIE 015 computation for data tabulated at 5 nm (the CIE tables): the summation at
  // that interval, which full:5 is exactly (bins_representation.h). full:1 would integrate
  // the tables' linear interpolation instead: 0.13 dE2000 mean, 0.35 max off under F11 on
  // TCS01-14. For data with finer structure (line spectra) pass --reference full:1.
  std::string reference = "full:5";
  std::string referenceExr;          // use this image instead of rendering a reference
  std::optional<int> spp;            // per representation (a power of two >= 2)
  std::optional<double> timeBudget;  // seconds per representation, instead of spp
  std::optional<int> referenceSpp;   // default: 4x spp (at least 64), 256 with a time budget
  std::optional<uint64_t> seed;      // default: the scene's
  // Each representation is rendered with each of these samplers (core/sampler.h); with more
  // than one, every result is named "REPR SAMPLER". Empty: the scene's sampler alone.
  std::vector<std::string> samplers;
  std::optional<int> width;          // override the resolution, keeping the aspect ratio
  std::optional<double> whiteY;      // Lab white luminance; default: reference Y, 99th pct
  std::string whitePoint = "scene";  // Lab white chromaticity (lab_white.h)
  double heatmapMax = 10.0;
  int threads = 0;
  std::string outputDir = "compare";
  std::string cacheDir;  // default: outputDir/.cache
  bool noCache = false;
  bool saveExr = false;  // also write every final image as EXR
};

struct SweepPoint {
  int spp = 0;
  double seconds = 0.0;  // cumulated render time of the chunks
  ErrorSplit error;
};

struct ReprComparison {
  std::string name;  // canonical ("full:5")
  int wavelengthSamples = 0;
  std::vector<SweepPoint> sweep;  // increasing spp; back() is the final image
  XyzImage image;                 // final mean image
  DeltaEMap map;                  // final dE2000 map
  const SweepPoint& last() const { return sweep.back(); }
};

struct ReferenceInfo {
  std::string representation;  // or the EXR's path
  bool fromFile = false;
  int spp = 0;
  double seconds = 0.0;
  bool cached = false;
  std::string cacheFile;
  double noiseRms = 0.0;
};

struct SceneComparison {
  std::string scenePath, name;
  int width = 0, height = 0;
  uint64_t seed = 0;
  double whiteY = 1.0;
  bool whiteGiven = false;
  bool whiteFallback = false;  // the reference is black at the percentile: Y = 1
  LabWhite white;              // chromaticity of the Lab white
  std::optional<double> timeBudget;
  ReferenceInfo reference;
  XyzImage referenceImage;
  std::vector<ReprComparison> reprs;
  std::map<std::string, std::string> files;  // role -> file name inside the output dir
};

// Renders and writes everything; one scene writes into outputDir, several into
// outputDir/<scene name>/ plus a combined summary. Returns the comparisons.
std::vector<SceneComparison> runCompare(const CompareOptions& options, std::ostream& log);

// Mean dE2000 at time t by log-log interpolation of the sweep; nullopt outside it.
std::optional<double> errorAtTime(const ReprComparison& r, double t);
// The time at which every representation's sweep has a point (the budget if one was set).
std::optional<double> equalTimePoint(const SceneComparison& c);

// "full:5" -> "full_5", "full:5(300-830nm)" -> "full_5_300-830nm": safe in file names on
// every system.
std::string fileSafe(const std::string& name);

}  // namespace prisme::analysis
