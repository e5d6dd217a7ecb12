#include "app/spectrum_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "app/cli_support.h"
#include "core/error.h"
#include "core/format.h"
#include "spectral/cie.h"
#include "spectral/colorimetry.h"
#include "spectral/representation_dispatch.h"
#include "spectral/reradiation_matrix.h"
#include "spectral/spectrum_file.h"
#include "spectral/spectrum_library.h"

namespace prisme::app {
namespace {

struct SpectrumOptions {
  std::string name;
  std::string illuminant = "d65";
  std::string representation = "full:5";
  std::string column;             // of a spectrum file with several value columns
  std::string ignoredByMatrices;  // the first of -i, -r, --column given, if any
};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

CurvePtr resolve(const std::string& nameOrPath, const std::string& column = {}) {
  if (hasNamedSpectrum(nameOrPath)) return namedSpectrum(nameOrPath);
  std::error_code ec;
  if (!std::filesystem::exists(nameOrPath, ec))
    return namedSpectrum(nameOrPath);  // throws, listing the known names
  SpectrumTable table = loadSpectrumTable(nameOrPath);
  const std::string names = joined(table.columnNames);
  if (column.empty() && table.columns.size() > 1)
    throw Error("prisme: error: '" + nameOrPath + "' has " + std::to_string(table.columns.size()) +
                " value columns" + (names.empty() ? "" : " (" + names + ")") +
                "; pick one with --column NAME");
  if (!column.empty() && std::find(table.columnNames.begin(), table.columnNames.end(), column) ==
                             table.columnNames.end())
    throw Error("prisme: error: --column '" + column + "': '" + nameOrPath +
                "' has no such column" +
                (names.empty() ? "; it names no columns (add a '# columns:' header)"
                               : "; its columns: " + names));
  return curveFromTable(table, column, nameOrPath);
}

// Built-in spectra and files alike say what they are in a '# kind: illuminant' header.
bool isEmitter(const std::string& nameOrPath) {
  const std::map<std::string, std::string> header = hasNamedSpectrum(nameOrPath)
                                                        ? embeddedTable(nameOrPath).header
                                                        : loadSpectrumTable(nameOrPath).header;
  auto it = header.find("kind");
  return it != header.end() && it->second == "illuminant";
}

bool isBfcPath(const std::string& name) {
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".bfc";
}

// A ratio to three decimals, or as a number where that would take more than a column.
std::string ratio(double v) {
  if (!(std::abs(v) < 1e6)) return formatNumber(v);
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << v;
  return s.str();
}

// Three coordinates to five decimals, or as numbers where that would take more than a
// column (a file of values near 1e30 must not print thirty digits).
std::string triple(const Vec3d& v) {
  std::ostringstream s;
  for (int i = 0; i < 3; ++i) {
    if (i) s << ' ';
    if (std::abs(v[i]) < 1e6)
      s << std::fixed << std::setprecision(5) << v[i];
    else
      s << formatNumber(v[i]);
  }
  return s.str();
}

// A bispectral matrix: what cleaning changed, then energy and quantum yield per excitation.
void printReradiation(const ReradiationMatrix& m) {
  const ReradiationCleaning& c = m.cleaning();
  std::cout << "reradiation matrix " << m.name() << ": emission " << m.emission().front() << "-"
            << m.emission().back() << " nm, excitation " << m.excitation().front() << "-"
            << m.excitation().back() << " nm\n";
  std::cout << std::setprecision(4);
  std::cout << "cleaning: " << c.negativeClamped << " negative entries clamped to 0 (lowest "
            << c.mostNegative << "), " << c.antiStokesZeroed << " anti-Stokes entries zeroed (sum "
            << c.antiStokesSum << ")\n";
  std::cout << "excitation nm   reflectance   energy out/in   quantum yield\n";
  for (size_t i = 0; i < m.excitation().size(); ++i) {
    double nm = m.excitation()[i];
    bool measured = nm >= m.emission().front();
    // Below the measured emission range the renderer holds the first measured reflectance.
    // Four decimals for a reflectance as measured; any other value as it is (a corrupt
    // 1e300 must not print as 100000).
    const double r = m.reflectance(nm);
    std::ostringstream shown;
    if (r >= 0.0 && r < 10.0)
      shown << std::fixed << std::setprecision(4) << r;
    else
      shown << formatNumber(r);
    std::cout << std::setw(13) << formatNumber(nm) << "   " << std::setw(11)
              << shown.str() + (measured ? "" : "*") << "   " << std::setw(13)
              << ratio(m.columnEnergy(i)) << "   " << std::setw(13) << ratio(m.quantumYield(i))
              << "\n";
  }
  if (m.excitation().front() < m.emission().front())
    std::cout << "* not measured (excitation below the emission range, " << m.emission().front()
              << " nm): the renderer holds the reflectance measured there; energy out/in "
                 "counts the measured reradiation only\n";
  // The check a scene applies to the matrix (scene/material_value.cpp), so that a file
  // checked here is one a scene accepts.
  if (std::optional<size_t> worst = m.mostEnergeticColumn()) {
    const double e = m.columnEnergy(*worst);
    const std::string at = std::to_string(static_cast<int>(m.excitation()[*worst])) + " nm";
    if (!std::isfinite(e) || e > kReradiationEnergyLimit)
      throw Error("prisme: error: reradiation matrix " + m.name() + " returns " + formatNumber(e) +
                  " times the energy it receives at " + at +
                  " excitation: a passive surface returns at most 1 (2% over is tolerated "
                  "as measurement noise), so a scene refuses it");
    if (e > 1.0)
      std::cout << "note: at " << at << " excitation it returns " << formatNumber(e)
                << " times the energy it receives (above 1 by measurement noise; up to "
                << kReradiationEnergyLimit << " is tolerated)\n";
  }
}

void run(const SpectrumOptions& o) {
  const bool matrix = hasMeasuredReradiation(o.name) || isBfcPath(o.name);
  // A matrix's table depends on no light and no representation: options that would not
  // change it are refused rather than ignored.
  if (matrix && !o.ignoredByMatrices.empty())
    throw Error("prisme: error: " + o.ignoredByMatrices +
                " does not apply to a reradiation "
                "matrix: its table is the same under every light and representation");
  if (hasMeasuredReradiation(o.name)) return printReradiation(measuredReradiation(o.name));
  if (isBfcPath(o.name)) return printReradiation(loadBfc(o.name));
  CurvePtr curve = resolve(o.name, o.column);
  CurvePtr light = resolve(o.illuminant);
  bool emitter = isEmitter(o.name);
  // A file without a kind header is read as a reflectance; a lamp's file read so says so.
  if (!emitter && curve->maxValue() > 1.0)
    std::cerr << "prisme: warning: '" << o.name << "' reaches " << formatNumber(curve->maxValue())
              << ", above the 1 a reflectance can reach; if it is a light, say so in its file "
                 "with a '# kind: illuminant' line\n";
  RepresentationSpec spec = RepresentationSpec::parse(o.representation);
  // Through the representation: project the colour signal (reflectance x illuminant, or
  // the emitter itself), then back to XYZ, normalised so the illuminant has Y = 1.
  Vec3d xyz = withRepresentation(spec, [&](const auto& repr) {
    auto wl = repr.sampleWavelengths(0.5f);
    if constexpr (std::decay_t<decltype(repr)>::kFixedWavelengths) {
      auto e = repr.project(*light, CurveRole::Emission, wl);
      double white = repr.toXyz(e, wl).y;
      if (emitter)
        return repr.toXyz(repr.project(*curve, CurveRole::Emission, wl), wl) /
               repr.toXyz(repr.project(*curve, CurveRole::Emission, wl), wl).y;
      return repr.toXyz(repr.project(*curve, CurveRole::Reflectance, wl) * e, wl) / white;
    } else {
      // Stochastic: average many independent wavelength sets (stratified u).
      Vec3d sum(0.0), white(0.0);
      const int n = 4096;
      for (int i = 0; i < n; ++i) {
        auto w = repr.sampleWavelengths((static_cast<float>(i) + 0.5f) / n);
        auto e = repr.project(*light, CurveRole::Emission, w);
        auto s = emitter ? repr.project(*curve, CurveRole::Emission, w)
                         : repr.project(*curve, CurveRole::Reflectance, w) * e;
        sum += repr.toXyz(s, w);
        white += repr.toXyz(emitter ? s : e, w);
      }
      return sum / white.y;
    }
  });
  // Normalised by the light's luminance, which a representation's samples may all miss (a
  // UV lamp seen through meyer's four wavelengths): a quotient of zeros would print NaN.
  if (!std::isfinite(xyz.x) || !std::isfinite(xyz.y) || !std::isfinite(xyz.z))
    throw Error("prisme: error: " + (emitter ? o.name : o.illuminant) +
                " has no luminance through " + spec.name() +
                " (no light at the wavelengths it samples, or none at all), so there is no "
                "white to normalise by");
  color::Xyy xyy = color::xyzToXyy(xyz);
  Vec3d whiteXyz = emitter ? xyz / xyz.y : spectrumToXyz(*light) / spectrumToXyz(*light).y;
  Vec3d lab = color::xyzToLab(xyz, whiteXyz);
  Vec3d rgb = color::xyzToLinearSrgb() * xyz;
  Vec3d encoded = color::linearToSrgbEncoded(glm::clamp(rgb, 0.0, 1.0));
  std::cout << std::fixed << std::setprecision(5);
  std::cout << "spectrum      " << curve->describe() << (emitter ? " (emitter)" : " (reflectance)")
            << "\n";
  if (!emitter) std::cout << "illuminant    " << light->describe() << "\n";
  std::cout << "representation " << spec.name() << "\n";
  // Relative colorimetry (CIE 15): the white's Y is 1, so the light's absolute level, which a
  // render does show, is not here.
  std::cout << "XYZ           " << triple(xyz)
            << "  (relative: " << (emitter ? "the emitter's own" : "the illuminant's")
            << " Y = 1)\n";
  std::cout << "xyY           " << triple(Vec3d(xyy.x, xyy.y, xyy.Y)) << "\n";
  std::cout << "CIELAB        " << triple(lab)
            << "  (white: " << (emitter ? "itself" : "the illuminant") << ")\n";
  std::cout << "linear sRGB   " << triple(rgb)
            << "  (Rec.709 primaries, D65 white, no adaptation)\n";
  std::cout << "sRGB 8-bit    " << static_cast<int>(std::lround(encoded.x * 255)) << " "
            << static_cast<int>(std::lround(encoded.y * 255)) << " "
            << static_cast<int>(std::lround(encoded.z * 255)) << "\n";
}

}  // namespace

void addSpectrumCommand(CLI::App& app) {
  auto options = std::make_shared<SpectrumOptions>();
  CLI::App* cmd = app.add_subcommand(
      "spectrum",
      "Print the XYZ / sRGB colour of a spectrum, relative: scaled so that the illuminant's "
      "Y (an emitter's own) is 1");
  cmd->add_option("name", options->name,
                  "spectrum name (d65, tcs01, cornell_red, ...) or file; a measured "
                  "reradiation matrix (ciba12, ...) or BFC file prints its cleaning and yields")
      ->required();
  CLI::Option* illuminant =
      cmd->add_option("-i,--illuminant", options->illuminant, "illuminant for reflectances")
          ->capture_default_str();
  CLI::Option* repr =
      cmd->add_option("-r,--repr", options->representation, "rgb, meyer, hero:N or full:STEP")
          ->check(representationName())
          ->capture_default_str();
  CLI::Option* column = cmd->add_option(
      "--column", options->column,
      "the value column of a spectrum file that has several (its '# columns:' names)");
  cmd->callback([options, illuminant, repr, column] {
    for (const CLI::Option* given : {illuminant, repr, column})
      if (given->count() > 0 && options->ignoredByMatrices.empty())
        options->ignoredByMatrices = given->get_name();
    run(*options);
  });
}

}  // namespace prisme::app
