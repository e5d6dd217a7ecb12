#include "core/format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace prisme {

namespace {

std::string nonFinite(double v) {
  return std::isnan(v) ? "nan" : v < 0 ? "-inf" : "inf";
}

// v rounded to `digits` significant digits (as printf's %g would round it).
double roundSignificant(double v, int digits) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
  return std::strtod(buf, nullptr);
}

}  // namespace

std::string formatSignificant(double v, int digits) {
  if (!std::isfinite(v)) return nonFinite(v);
  if (digits < 1) digits = 1;
  v = roundSignificant(v, digits);
  if (v == 0.0) return "0";
  // Decimals so that exactly `digits` significant digits show, then trailing zeros cut.
  int magnitude = static_cast<int>(std::floor(std::log10(std::abs(v))));
  int decimals = std::max(0, digits - 1 - magnitude);
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

std::string formatCount(double n) {
  if (!std::isfinite(n)) return nonFinite(n);
  static const char* const kPrefixes[] = {"", " k", " M", " G", " T", " P"};
  n = roundSignificant(n, 3);
  int p = 0;
  while (std::abs(n) >= 1000.0 && p < 5) {
    n = roundSignificant(n / 1000.0, 3);
    ++p;
  }
  return formatSignificant(n) + kPrefixes[p];
}

std::string formatRate(double perSecond, std::string_view unit) {
  return formatCount(perSecond) + " " + std::string(unit) + "/s";
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds)) return nonFinite(seconds) + " s";
  if (seconds < 0.0) {
    // Appended, not "-" + ...: that trips GCC 12's false -Wrestrict (PR 105329).
    std::string s = "-";
    s += formatDuration(-seconds);
    return s;
  }
  if (seconds == 0.0) return "0 s";
  // Rounded first, so 0.99996 s reads "1 s" rather than "1000 ms".
  double r = roundSignificant(seconds, 3);
  if (r < 1e-6) return formatSignificant(seconds * 1e9) + " ns";
  if (r < 1e-3) return formatSignificant(seconds * 1e6) + " µs";
  if (r < 1.0) return formatSignificant(seconds * 1e3) + " ms";
  if (r < 60.0) return formatSignificant(seconds) + " s";
  long long s = std::llround(seconds);
  char buf[64];
  if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%lld min %lld s", s / 60, s % 60);
  } else {
    long long m = (s + 30) / 60;  // to the nearest minute
    std::snprintf(buf, sizeof buf, "%lld h %02lld min", m / 60, m % 60);
  }
  return buf;
}

std::string formatNumber(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace prisme
