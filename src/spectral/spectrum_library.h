#pragma once
// Spectra by name: the tables compiled in from spectra/ ("d65", "cornell_white", "tcs01"),
// and spectrum files named by path in a scene.
#include <string>
#include <string_view>
#include <vector>

#include "spectral/spectral_curve.h"
#include "spectral/spectrum_file.h"

namespace prisme {

// Case-insensitive; "D65" and "d65" are the same. Throws prisme::Error listing known names.
CurvePtr namedSpectrum(std::string_view name);
bool hasNamedSpectrum(std::string_view name);
std::vector<std::string> namedSpectrumList();
const SpectrumTable& embeddedTable(std::string_view name);

// Loads a spectrum file; `column` picks one of several value columns ("" = the only one).
CurvePtr loadSpectrumCurve(const std::string& path, std::string_view column = {});

CurvePtr curveFromTable(const SpectrumTable& table, std::string_view column, std::string name);

}  // namespace prisme
