#include "scene/spectrum_value.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/format.h"
#include "core/input_files.h"
#include "core/suggest.h"
#include "scene/json_reader.h"
#include "spectral/curve_checks.h"
#include "spectral/rgb_upsampling.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

const char* const kForms =
    "a number, a spectrum name, a spectrum file, [r, g, b], [[nm, value], ...] or an object "
    "with one of 'rgb', 'blackbody', 'gaussian', 'file', 'table', 'name'";

CurvePtr fromRgb(const json::Value& v, SpectrumRole role) {
  if (!v.isArray() || v.size() != 3)
    throw v.error("expected an array of 3 numbers (linear Rec.709 RGB), found " +
                  std::string(json::describe(v.type())));
  Vec3d rgb;
  for (int i = 0; i < 3; ++i) {
    const json::Value& c = v[i];
    double x = c.asNumber();
    if (!std::isfinite(x) || x < 0.0)
      throw c.error("RGB component " + formatNumber(x) +
                    " must be finite and >= 0 (a spectrum cannot be negative)");
    // Checked here rather than left to RgbAlbedoCurve so that the caret points at the
    // offending component.
    if (role == SpectrumRole::Reflectance && x > 1.0)
      throw c.error("RGB reflectance component " + formatNumber(x) +
                    " exceeds 1 (a surface cannot reflect more light than it receives)");
    rgb[i] = x;
  }
  try {
    switch (role) {
      case SpectrumRole::Reflectance:
        return std::make_shared<RgbAlbedoCurve>(rgb);
      case SpectrumRole::Emission:
        return std::make_shared<RgbIlluminantCurve>(rgb);
      case SpectrumRole::Unbounded:
        return std::make_shared<RgbUnboundedCurve>(rgb);
    }
  } catch (const Error& e) {
    throw v.error(e.what());
  }
  throw v.error("unknown spectrum role");
}

CurvePtr fromTable(const json::Value& v) {
  if (!v.isArray() || v.size() == 0)
    throw v.error("expected a non-empty array of [wavelength, value] pairs");
  std::vector<double> nm, values;
  for (const json::Value& pair : v.items()) {
    if (!pair.isArray() || pair.size() != 2 || !pair[0].isNumber() || !pair[1].isNumber())
      throw pair.error("expected a [wavelength, value] pair of numbers");
    double w = pair[0].asNumber(), x = pair[1].asNumber();
    if (!std::isfinite(w) || w <= 0.0)
      throw pair[0].error("wavelength " + formatNumber(w) + " nm must be finite and positive");
    if (!nm.empty() && !(w > nm.back()))
      throw pair[0].error("wavelength " + formatNumber(w) + " nm does not increase (previous " +
                          formatNumber(nm.back()) + " nm)");
    if (!std::isfinite(x)) throw pair[1].error("spectrum value must be finite");
    if (x < 0.0)
      throw pair[1].error("spectrum value " + formatNumber(x) +
                          " is negative (a spectrum cannot be negative)");
    nm.push_back(w);
    values.push_back(x);
  }
  return std::make_shared<PiecewiseLinearCurve>(std::move(nm), std::move(values), "inline table");
}

// `at` is the value that named the file, `columnValue` the optional "column" member.
CurvePtr fromFile(const json::Value& at, const std::string& file, const json::Value* columnValue) {
  std::filesystem::path path = resolveScenePath(at, file);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw at.error("spectrum file '" + file + "' not found (resolved to " + displayPath(path) +
                   ")");
  // A directory opens and reads as empty on Linux, which would give a baffling message.
  if (std::filesystem::is_directory(path, ec))
    throw at.error("spectrum file '" + file + "' is a directory (resolved to " + displayPath(path) +
                   ")");
  SpectrumTable table;
  try {
    table = loadSpectrumTable(path.string());
  } catch (const Error& e) {
    throw referencedFrom(e, at);
  }
  std::string column;
  if (columnValue) {
    column = columnValue->asString();
    bool found = false;
    for (const std::string& name : table.columnNames) found = found || name == column;
    if (!found)
      throw columnValue->error("spectrum file '" + file + "' has no column '" + column + "'" +
                               (table.columnNames.empty()
                                    ? "; it names no columns (add a '# columns:' header)"
                                    : "; its columns: " + joined(table.columnNames)));
  } else if (table.columns.size() > 1) {
    throw at.error("spectrum file '" + file + "' has " + std::to_string(table.columns.size()) +
                   " value columns" +
                   (table.columnNames.empty() ? "" : " (" + joined(table.columnNames) + ")") +
                   "; pick one with {\"file\": ..., \"column\": ...}");
  }
  try {
    return curveFromTable(table, column, file);
  } catch (const Error& e) {
    throw referencedFrom(e, at);
  }
}

// The embedded tables a SPECTRUM may name: those of one value column (the metals' n, k pairs
// and the observer's x, y, z are named otherwise: "metal", and never).
std::vector<std::string> singleSpectrumNames() {
  std::vector<std::string> names;
  for (const std::string& n : namedSpectrumList())
    if (embeddedTable(n).columns.size() == 1) names.push_back(n);
  return names;
}

CurvePtr fromName(const json::Value& v) {
  const std::string& name = v.asString();
  if (!hasNamedSpectrum(name))
    throw v.error("unknown spectrum '" + name + "'; known spectra: " +
                  joined(singleSpectrumNames()) + didYouMean(name, singleSpectrumNames()));
  return namedSpectrum(name);
}

// A string is a built-in name first: the embedded tables must not be shadowed by a stray
// file of the same name next to the scene.
CurvePtr fromString(const json::Value& v) {
  const std::string& text = v.asString();
  if (text.empty()) throw v.error("an empty string names no spectrum");
  if (hasNamedSpectrum(text)) return namedSpectrum(text);
  std::filesystem::path path = resolveScenePath(v, text);
  std::error_code ec;
  bool looksLikePath =
      text.find('/') != std::string::npos || std::filesystem::path(text).has_extension();
  if (!looksLikePath && !std::filesystem::exists(path, ec))
    throw v.error("'" + text + "' is neither a known spectrum nor a spectrum file (resolved to " +
                  displayPath(path) + "); known spectra: " + joined(singleSpectrumNames()) +
                  didYouMean(text, singleSpectrumNames()));
  return fromFile(v, text, nullptr);
}

CurvePtr fromObject(const json::Value& v, SpectrumRole role) {
  json::ObjectReader r(v, "spectrum");
  static const char* const kKeys[] = {"rgb", "blackbody", "gaussian", "file", "table", "name"};
  for (const char* key : kKeys) r.optional(key);
  const json::Value* column = r.optional("column");
  r.optional("scale");
  r.finish();
  // In file order, so that "both 'a' and 'b'" reads like the file and points at the second.
  const json::Member* form = nullptr;
  for (const json::Member& m : v.members()) {
    if (m.key == "column" || m.key == "scale") continue;
    if (form)
      throw v.keyError(m.key,
                       "a spectrum object takes one of 'rgb', 'blackbody', 'gaussian', "
                       "'file', 'table', 'name', but this one has both '" +
                           form->key + "' and '" + m.key + "'");
    form = &m;
  }
  if (!form)
    throw v.error(
        "a spectrum object needs one of 'rgb', 'blackbody', 'gaussian', 'file', 'table', 'name'");
  if (column && form->key != "file")
    throw v.keyError("column", "'column' applies only to a spectrum given by 'file'");
  double scale = r.number("scale", 1.0);
  if (const json::Value* s = v.find("scale"); s && !(std::isfinite(scale) && scale >= 0.0))
    throw s->error("spectrum scale " + formatNumber(scale) + " must be finite and >= 0");

  const json::Value& body = form->value;
  std::string_view kind = form->key;
  CurvePtr curve;
  if (kind == "rgb") {
    curve = fromRgb(body, role);
  } else if (kind == "blackbody") {
    double kelvin = body.asNumber();
    if (!(kelvin > 0.0 && std::isfinite(kelvin)))
      throw body.error("blackbody temperature " + formatNumber(kelvin) +
                       " K must be positive and finite");
    curve = std::make_shared<BlackbodyCurve>(kelvin);
  } else if (kind == "gaussian") {
    // [peak, FWHM] in nm: a band of height 1 ("scale" sets it).
    if (body.type() != json::Type::Array || body.items().size() != 2)
      throw body.error("'gaussian' takes [peak nm, full width at half maximum nm]");
    double peak = body[0].asNumber(), fwhm = body[1].asNumber();
    if (!(peak > 0.0 && std::isfinite(peak)))
      throw body[0].error("Gaussian peak " + formatNumber(peak) + " nm must be positive");
    if (!(fwhm > 0.0 && std::isfinite(fwhm)))
      throw body[1].error("Gaussian width " + formatNumber(fwhm) + " nm must be positive");
    curve = std::make_shared<GaussianCurve>(peak, fwhm);
  } else if (kind == "file") {
    curve = fromFile(body, body.asString(), column);
  } else if (kind == "table") {
    curve = fromTable(body);
  } else {
    curve = fromName(body);
  }
  return scale == 1.0 ? curve : std::make_shared<ScaledCurve>(curve, scale);
}

CurvePtr build(const json::Value& v, SpectrumRole role) {
  switch (v.type()) {
    case json::Type::Number: {
      double x = v.asNumber();
      if (!std::isfinite(x) || x < 0.0)
        throw v.error("constant spectrum " + formatNumber(x) +
                      " must be finite and >= 0 (a spectrum cannot be negative)");
      return std::make_shared<ConstantCurve>(x);
    }
    case json::Type::String:
      return fromString(v);
    case json::Type::Array: {
      if (v.size() == 0)
        throw v.error(std::string("an empty array is not a spectrum; use ") + kForms);
      bool allNumbers = true, allArrays = true;
      for (const json::Value& e : v.items()) {
        allNumbers = allNumbers && e.isNumber();
        allArrays = allArrays && e.isArray();
      }
      if (allNumbers && v.size() == 3) return fromRgb(v, role);
      if (allArrays) return fromTable(v);
      throw v.error("expected [r, g, b] or [[wavelength, value], ...], found an array of " +
                    std::to_string(v.size()) + (allNumbers ? " numbers" : " mixed elements"));
    }
    case json::Type::Object:
      return fromObject(v, role);
    default:
      throw v.error("expected a spectrum (" + std::string(kForms) + "), found " +
                    std::string(json::describe(v.type())));
  }
}

}  // namespace

CurvePtr parseSpectrum(const json::Value& value, SpectrumRole role) {
  CurvePtr curve = build(value, role);
  // Spectrum files are not checked for sign by their parser, and a negative value anywhere
  // would make a renderer produce negative radiance. Every representation samples inside
  // 300-830 nm: a 1 nm grid over it and every table knot there (checkWavelengths).
  for (double nm : checkWavelengths(*curve)) {
    double x = curve->eval(nm);
    if (!(x >= 0.0) || !std::isfinite(x))
      throw value.error("spectrum is " + std::string(std::isfinite(x) ? "negative" : "not finite") +
                        " at " + formatNumber(nm) + " nm (value " + formatNumber(x) + ")");
  }
  return curve;
}

void checkEmissionFits(const SpectralCurve& curve, const json::Value& at, const std::string& what,
                       double largest) {
  double peak = largest, peakNm = 0.0;
  for (double nm = kLambdaMinUv; nm <= kLambdaMax; nm += 1.0)
    if (double v = curve.eval(nm); !(v <= peak)) peak = v, peakNm = nm;
  if (peak > kMaxEmission)
    throw at.error(what + " reaches " + formatNumber(peak) +
                   (peakNm > 0.0 ? " at " + formatNumber(peakNm) + " nm" : std::string()) +
                   ", beyond " + formatNumber(kMaxEmission) +
                   ": the renderer works in single precision (largest 3.4e38), where light this "
                   "strong overflows; lower the scale or the values");
  if (peak > 0.0 && peak < kMinEmission)
    throw at.error(what + " peaks at only " + formatNumber(peak) + ", below " +
                   formatNumber(kMinEmission) +
                   ": the renderer works in single precision (smallest normal 1.2e-38), where "
                   "light this weak flushes to zero; raise the scale or the values (an emission "
                   "of 0 is fine)");
}

std::filesystem::path resolveScenePath(const json::Value& at, const std::string& relative) {
  // The operating system reads a path up to its first NUL: "a.spd\u0000.txt" would open
  // "a.spd", a file the scene does not name.
  if (size_t nul = relative.find('\0'); nul != std::string::npos)
    throw at.error("the file name contains a NUL character (\\u0000) after '" +
                   relative.substr(0, nul) + "'; no file name can hold one");
  std::filesystem::path path(relative);
  if (!path.is_absolute() && at.doc())
    path = std::filesystem::path(at.doc()->fileName()).parent_path() / path;
  recordInputFile(path);
  return path;
}

std::string displayPath(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  return (ec ? path : absolute).lexically_normal().string();
}

std::string listItemName(const json::Value& item, std::string_view kind, size_t index) {
  const json::Value* type = item.isObject() ? item.find("type") : nullptr;
  std::string name = std::string(kind) + " " + std::to_string(index);
  if (type && type->isString()) name += " (" + type->asString() + ")";
  return name;
}

void declareKeys(json::ObjectReader& reader, std::initializer_list<std::string_view> keys) {
  for (std::string_view key : keys) reader.optional(key);
  reader.finish();
}

Error referencedFrom(const std::exception& error, const json::Value& at) {
  std::ostringstream out;
  out << error.what() << "\nreferenced from "
      << (at.doc() ? at.doc()->fileName() : std::string("<input>")) << ':' << at.line() << ':'
      << at.column();
  if (at.doc()) out << quotedLine(lineOf(at.doc()->text(), at.line()), at.column());
  return Error(out.str());
}

}  // namespace prisme
