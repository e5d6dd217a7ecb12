#include "spectral/spectrum_library.h"

#include <algorithm>
#include <map>
#include <mutex>

#include "core/error.h"
#include "spectral/embedded_data.h"

namespace prisme {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return out;
}

// Parsed once, on first use: the embedded text is small and every later lookup is cheap.
const std::map<std::string, SpectrumTable>& tables() {
  static const std::map<std::string, SpectrumTable> all = [] {
    std::map<std::string, SpectrumTable> m;
    for (const embedded::File& f : embedded::files()) {
      std::string name(f.name);
      size_t dot = name.rfind('.');
      if (dot == std::string::npos || name.substr(dot) != ".spd") continue;
      m.emplace(lower(name.substr(0, dot)), parseSpectrumTable(f.content, "spectra/" + name));
    }
    return m;
  }();
  return all;
}

}  // namespace

bool hasNamedSpectrum(std::string_view name) {
  return tables().count(lower(name)) > 0;
}

std::vector<std::string> namedSpectrumList() {
  std::vector<std::string> names;
  for (const auto& [name, table] : tables()) names.push_back(name);
  return names;
}

const SpectrumTable& embeddedTable(std::string_view name) {
  auto it = tables().find(lower(name));
  if (it == tables().end()) {
    std::string known;
    for (const auto& n : namedSpectrumList()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown spectrum '" + std::string(name) + "'; known spectra: " + known);
  }
  return it->second;
}

CurvePtr curveFromTable(const SpectrumTable& table, std::string_view column, std::string name) {
  return std::make_shared<PiecewiseLinearCurve>(table.wavelengths, table.column(column),
                                                std::move(name));
}

CurvePtr namedSpectrum(std::string_view name) {
  // Curves are shared: the same name always gives the same object.
  static std::mutex mutex;
  static std::map<std::string, CurvePtr> cache;
  std::lock_guard<std::mutex> lock(mutex);
  std::string key = lower(name);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  CurvePtr curve = curveFromTable(embeddedTable(key), {}, key);
  cache.emplace(key, curve);
  return curve;
}

CurvePtr loadSpectrumCurve(const std::string& path, std::string_view column) {
  return curveFromTable(loadSpectrumTable(path), column, path);
}

}  // namespace prisme
