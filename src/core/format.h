#pragma once
// Numbers as people read them in printed summaries and tables: three significant digits,
// never an exponent, SI prefixes for counts and rates and a unit for durations
// ("1.24 M rays/s", "84.8 ms", "2.8 s"). Machine-readable outputs (CSV, JSON, EXR
// metadata) keep full precision and do not use these.
#include <string>
#include <string_view>

namespace prisme {

// A number as an error message quotes a scene's value: std::ostream's default form (up to six
// significant digits, an exponent for very large or small values): 0.5 -> "0.5", 1e20 -> "1e+20".
std::string formatNumber(double x);

// `digits` significant digits in positional notation, trailing zeros dropped:
// 0.0848195 -> "0.0848", 2.80 -> "2.8", 1240670 -> "1240000", -3.5 -> "-3.5".
// Non-finite values give "inf", "-inf" or "nan".
std::string formatSignificant(double v, int digits = 3);

// A count with an SI prefix (k, M, G, T, P) once it reaches 1000: 850 -> "850",
// 1240670 -> "1.24 M", 999999 -> "1 M" (the prefix follows the rounded value).
std::string formatCount(double n);

// formatCount of a per-second rate followed by "<unit>/s": "1.24 M rays/s", "850 rays/s".
std::string formatRate(double perSecond, std::string_view unit);

// A duration in the largest unit that keeps it at or above 1: "412 ns", "3.1 µs",
// "84.8 ms", "2.8 s", below a minute; then "3 min 12 s" and "2 h 05 min".
std::string formatDuration(double seconds);

}  // namespace prisme
