#include "analysis/report_writers.h"

#include <cctype>
#include <cstdio>
#include <sstream>

#include "core/format.h"

namespace prisme::analysis {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string sig(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

namespace {

// Past the budget by more than the 3% a budgeted render keeps to.
bool overBudget(const SceneComparison& c, const ReprComparison& r) {
  return c.timeBudget && !r.sweep.empty() && r.last().seconds > 1.03 * *c.timeBudget;
}

double samplesPerSecond(const SceneComparison& c, const SweepPoint& p) {
  return p.seconds > 0.0 ? static_cast<double>(c.width) * c.height * p.spp / p.seconds : 0.0;
}

// The bias column: a number only where the split resolves it (error_split.h).
std::string biasCell(const ErrorSplit& e) {
  return e.biasResolved ? fixed(e.biasRms, 2) : std::string("not resolved");
}

// "A (the scene's illuminant)": the chromaticity of the Lab white and why.
std::string whiteName(const SceneComparison& c) {
  const std::string n = displayName(c.white);
  return c.white.source.empty() ? n : n + " (" + c.white.source + ")";
}

std::string whiteSource(const SceneComparison& c) {
  return c.whiteGiven      ? "given with --white"
         : c.whiteFallback ? kWhiteFallbackSource
                           : "99th percentile of the reference's Y";
}

}  // namespace

std::optional<EqualTime> equalTime(const SceneComparison& c) {
  std::optional<double> t = equalTimePoint(c);
  if (!t) return std::nullopt;
  EqualTime e;
  e.seconds = *t;
  double best = 1e300;
  for (const ReprComparison& r : c.reprs) {
    std::optional<double> err =
        c.timeBudget ? std::optional<double>(r.last().error.total.mean) : errorAtTime(r, *t);
    e.errors.emplace_back(r.name, err);
    if (err && *err < best) best = *err, e.closest = r.name;
  }
  return e;
}

std::string markdownTable(const SceneComparison& c) {
  std::ostringstream o;
  o << "| representation | λ samples | spp | time | samples/s | dE2000 mean | p95 | max | "
       "noise rms | bias rms |\n";
  o << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const ReprComparison& r : c.reprs) {
    const SweepPoint& p = r.last();
    const ErrorSplit& e = p.error;
    o << "| " << r.name << " | " << r.wavelengthSamples << " | " << p.spp << " | "
      << formatDuration(p.seconds) << " | " << formatCount(samplesPerSecond(c, p)) << " | "
      << fixed(e.total.mean, 2) << " | " << fixed(e.total.p95, 2) << " | " << fixed(e.total.max, 2)
      << " | " << fixed(e.noiseRms, 2) << " | " << biasCell(e) << " |\n";
  }
  o << "\nReference: ";
  if (c.reference.fromFile) {
    o << "`" << c.reference.representation << "` (noise unknown, taken as 0)";
  } else {
    o << c.reference.representation << " at " << c.reference.spp << " spp ("
      << formatDuration(c.reference.seconds) << (c.reference.cached ? ", from the cache" : "")
      << "), noise rms " << fixed(c.reference.noiseRms, 3);
  }
  o << ". Lab white: " << whiteName(c) << " at Y = " << formatSignificant(c.whiteY, 4) << " ("
    << whiteSource(c) << "). " << c.width << "x" << c.height << " pixels, seed " << c.seed << ".\n";
  if (std::optional<EqualTime> e = equalTime(c)) {
    o << "\nEqual time (" << (c.timeBudget ? "budget " : "") << formatDuration(e->seconds) << "): ";
    bool first = true;
    for (const auto& [name, err] : e->errors) {
      o << (first ? "" : ", ") << name << " " << (err ? fixed(*err, 2) : std::string("n/a"));
      first = false;
    }
    if (!e->closest.empty()) o << " — closest: **" << e->closest << "**";
    o << ".\n";
  } else if (c.reprs.size() > 1) {
    // Said, not left out: the sweeps did not overlap in time (one representation's first
    // point came after another's last).
    o << "\nEqual time: none; the representations' sweeps share no time (the slowest one's "
         "first point took longer than the fastest one's last). Compare them at equal error "
         "in error_vs_time.svg, or give --time-budget.\n";
  }
  // A representation whose fewest samples (2 spp, and its preparation) take longer than the
  // budget cannot be compared at equal time: said, with what it took.
  for (const ReprComparison& r : c.reprs)
    if (overBudget(c, r))
      o << "\n**Over the budget:** " << r.name << " took " << formatDuration(r.last().seconds)
        << " at its minimum of " << r.last().spp << " spp, more than the "
        << formatDuration(*c.timeBudget) << " budget; its errors are not at equal time.\n";
  return o.str();
}

std::string csvTable(const SceneComparison& c) {
  std::ostringstream o;
  o << "representation,wavelength_samples,spp,seconds,samples_per_second,de_mean,de_p95,de_max,"
       "de_rms,noise_rms,bias_rms,bias_resolved,bias_rms_upper\n";
  for (const ReprComparison& r : c.reprs) {
    const SweepPoint& p = r.last();
    const ErrorSplit& e = p.error;
    o << r.name << "," << r.wavelengthSamples << "," << p.spp << "," << sig(p.seconds, 6) << ","
      << sig(samplesPerSecond(c, p), 6) << "," << sig(e.total.mean, 6) << "," << sig(e.total.p95, 6)
      << "," << sig(e.total.max, 6) << "," << sig(e.total.rms, 6) << "," << sig(e.noiseRms, 6)
      << "," << sig(e.biasRms, 6) << "," << (e.biasResolved ? 1 : 0) << ","
      << sig(e.biasRmsUpper, 6) << "\n";
  }
  return o.str();
}

std::string sweepCsv(const SceneComparison& c) {
  std::ostringstream o;
  o << "representation,spp,seconds,de_mean,de_p95,de_max,de_rms,noise_rms,bias_rms,bias_resolved,"
       "bias_rms_upper\n";
  for (const ReprComparison& r : c.reprs)
    for (const SweepPoint& p : r.sweep)
      o << r.name << "," << p.spp << "," << sig(p.seconds, 6) << "," << sig(p.error.total.mean, 6)
        << "," << sig(p.error.total.p95, 6) << "," << sig(p.error.total.max, 6) << ","
        << sig(p.error.total.rms, 6) << "," << sig(p.error.noiseRms, 6) << ","
        << sig(p.error.biasRms, 6) << "," << (p.error.biasResolved ? 1 : 0) << ","
        << sig(p.error.biasRmsUpper, 6) << "\n";
  return o.str();
}

namespace {

void writeSplit(JsonWriter& w, const ErrorSplit& e) {
  w.field("noise_rms", e.noiseRms).field("bias_rms", e.biasRms);
  w.field("bias_resolved", e.biasResolved).field("bias_rms_upper", e.biasRmsUpper);
  w.field("bias_squared", e.biasSquared).field("bias_squared_stderr", e.biasSquaredStdErr);
  w.field("linear_rms", e.linearRms);
}

void writeStats(JsonWriter& w, const ErrorStats& s) {
  w.beginObject().field("mean", s.mean).field("p95", s.p95).field("max", s.max).field("rms", s.rms);
  w.endObject();
}

}  // namespace

void writeComparison(JsonWriter& w, const SceneComparison& c) {
  w.beginObject();
  w.field("scene", c.scenePath).field("name", c.name);
  w.key("resolution").beginArray().value(c.width).value(c.height).endArray();
  w.field("seed", c.seed);
  w.key("time_budget");
  c.timeBudget ? w.value(*c.timeBudget) : w.null();
  w.key("white").beginObject().field("Y", c.whiteY).field("chromaticity", c.white.name);
  w.field("chromaticity_source", c.white.source);
  w.key("xyz").beginArray();
  for (int k = 0; k < 3; ++k) w.value(c.white.xyz[k] * c.whiteY / c.white.xyz.y);
  w.endArray();
  w.field("source", whiteSource(c)).endObject();
  w.key("reference").beginObject();
  w.field("representation", c.reference.representation).field("from_file", c.reference.fromFile);
  w.field("spp", c.reference.spp).field("seconds", c.reference.seconds);
  w.field("cached", c.reference.cached).field("noise_rms", c.reference.noiseRms);
  w.field("cache_file", c.reference.cacheFile).endObject();
  w.key("representations").beginArray();
  for (const ReprComparison& r : c.reprs) {
    const SweepPoint& p = r.last();
    w.beginObject().field("name", r.name).field("wavelength_samples", r.wavelengthSamples);
    w.field("spp", p.spp).field("seconds", p.seconds).field("over_budget", overBudget(c, r));
    w.field("samples_per_second", samplesPerSecond(c, p));
    w.key("de2000");
    writeStats(w, p.error.total);
    writeSplit(w, p.error);
    auto heat = c.files.find("heatmap:" + r.name);
    w.field("heatmap", heat != c.files.end() ? heat->second : std::string());
    w.key("sweep").beginArray();
    for (const SweepPoint& q : r.sweep) {
      w.beginObject().field("spp", q.spp).field("seconds", q.seconds);
      w.key("de2000");
      writeStats(w, q.error.total);
      writeSplit(w, q.error);
      w.endObject();
    }
    w.endArray().endObject();
  }
  w.endArray();
  w.key("equal_time");
  if (std::optional<EqualTime> e = equalTime(c)) {
    w.beginObject().field("seconds", e->seconds).field("closest", e->closest);
    w.key("mean_de2000").beginObject();
    for (const auto& [name, err] : e->errors) {
      w.key(name);
      err ? w.value(*err) : w.null();
    }
    w.endObject().endObject();
  } else {
    w.null();
  }
  w.key("files").beginObject();
  for (const auto& [role, file] : c.files) w.field(role, file);
  w.endObject().endObject();
}

std::string comparisonJson(const SceneComparison& c) {
  JsonWriter w;
  writeComparison(w, c);
  return w.str();
}

std::string summaryMarkdown(const std::vector<SceneComparison>& all) {
  std::ostringstream o;
  for (const SceneComparison& c : all)
    o << "### " << c.name << "\n\n`" << c.scenePath << "`\n\n" << markdownTable(c) << "\n";
  return o.str();
}

std::string summaryJson(const std::vector<SceneComparison>& all) {
  JsonWriter w;
  w.beginObject().key("scenes").beginArray();
  for (const SceneComparison& c : all) writeComparison(w, c);
  w.endArray().endObject();
  return w.str();
}

}  // namespace prisme::analysis
