#include "image/spectral_channels.h"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

#include "image/exr_io.h"

namespace prisme {

namespace {

constexpr double kSpeedOfLight = 299792458.0;  // m/s

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

std::optional<double> siPrefix(std::string_view prefix) {
  struct Entry {
    std::string_view name;
    double factor;
  };
  static constexpr std::array<Entry, 21> kPrefixes{{
      {"", 1.0},    {"Y", 1e24},  {"Z", 1e21},  {"E", 1e18}, {"P", 1e15},  {"T", 1e12},
      {"G", 1e9},   {"M", 1e6},   {"k", 1e3},   {"h", 1e2},  {"da", 1e1},  {"d", 1e-1},
      {"c", 1e-2},  {"m", 1e-3},  {"u", 1e-6},  {"n", 1e-9}, {"p", 1e-12}, {"f", 1e-15},
      {"a", 1e-18}, {"z", 1e-21}, {"y", 1e-24},
  }};
  for (const Entry& e : kPrefixes) {
    if (e.name == prefix) return e.factor;
  }
  return std::nullopt;
}

}  // namespace

namespace {

// "<nm with six decimals, comma as the decimal point>nm".
std::string wavelengthSuffix(double nm) {
  // to_chars, unlike printf, ignores the C locale, whose decimal point could be a comma
  // already (or something else entirely).
  std::array<char, 64> buffer{};
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), nm, std::chars_format::fixed, 6);
  std::string value(buffer.data(), result.ptr);
  for (char& c : value) {
    if (c == '.') c = ',';
  }
  return value + "nm";
}

}  // namespace

std::string emissiveChannelName(double nm) {
  return "S0." + wavelengthSuffix(nm);
}

std::string reflectiveChannelName(double nm) {
  return "T." + wavelengthSuffix(nm);
}

std::optional<double> parseSpectralChannel(std::string_view name) {
  if (name.size() >= 3 && name[0] == 'S' && name[1] >= '0' && name[1] <= '3' && name[2] == '.') {
    name.remove_prefix(3);
  } else if (name.size() >= 2 && name[0] == 'T' && name[1] == '.') {
    name.remove_prefix(2);
  } else {
    return std::nullopt;
  }

  // Number: digits, optional ',' and digits, optional exponent. The exponent is only
  // taken when digits follow, so "550Em" stays 550 exametres as in the reference regex.
  std::string number;
  std::size_t i = 0;
  bool anyDigit = false;
  for (; i < name.size() && isDigit(name[i]); ++i, anyDigit = true) number += name[i];
  if (i < name.size() && name[i] == ',') {
    number += '.';
    for (++i; i < name.size() && isDigit(name[i]); ++i, anyDigit = true) number += name[i];
  }
  if (!anyDigit) return std::nullopt;
  if (i < name.size() && (name[i] == 'e' || name[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < name.size() && (name[j] == '+' || name[j] == '-')) ++j;
    if (j < name.size() && isDigit(name[j])) {
      number += 'e';
      number.append(name.substr(i + 1, j - i - 1));
      for (i = j; i < name.size() && isDigit(name[i]); ++i) number += name[i];
    }
  }

  double value = 0.0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (ec != std::errc() || end != number.data() + number.size()) return std::nullopt;

  const std::string_view unit = name.substr(i);
  double nm = 0.0;
  if (unit.ends_with("Hz")) {
    const auto factor = siPrefix(unit.substr(0, unit.size() - 2));
    if (!factor || value <= 0.0) return std::nullopt;
    nm = kSpeedOfLight / (value * *factor) * 1e9;
  } else if (unit.ends_with("m")) {
    const auto factor = siPrefix(unit.substr(0, unit.size() - 1));
    if (!factor) return std::nullopt;
    nm = value * *factor * 1e9;
  } else {
    return std::nullopt;
  }
  if (!std::isfinite(nm) || nm <= 0.0) return std::nullopt;
  return nm;
}

void addSpectralLayoutAttributes(ExrImage& image) {
  image.stringAttributes["spectralLayoutVersion"] = "1.0";
  image.stringAttributes["emissiveUnits"] = "W.m^-2.sr^-1";
}

}  // namespace prisme
