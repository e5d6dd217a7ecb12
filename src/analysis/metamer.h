#pragma once
// A metameric pair by construction: r± = base ± amplitude * b, where b is a metameric black
// for an illuminant: a spectrum whose colour signal b * E integrates to zero against all
// three colour matching functions, so r+ and r- have the same XYZ under E and, in general,
// different XYZ under any other illuminant.
//
// The pair is tabulated every 5 nm (linear in between, as prisme reads tables), and b is
// made null for both integration rules the renderer uses: the 5 nm sum over the table
// nodes (full:5, the CIE tables' own rule) and the 1 nm trapezoid over the linearly
// interpolated curves (full:1, hero's continuous integral, rgb's projection).
#include <string>
#include <vector>

#include "spectral/spectral_curve.h"

namespace prisme::analysis {

struct MetamericPair {
  std::vector<double> nm;           // 360..830 every 5 nm
  std::vector<double> base, black;  // black: unit maximum magnitude
  double amplitude = 0.0;
  std::vector<double> plus() const;
  std::vector<double> minus() const;
};

struct MetamerDesign {
  double baseReflectance = 0.45;  // a mid grey, the classic carrier of metamerism
  double amplitude = 0.15;
  // The metameric black starts as a windowed sine over the visible range; its period
  // decides which illuminants tell the pair apart.
  double periodNm = 160.0;
  double phase = 0.7853981633974483;  // radians (pi/4)
};

MetamericPair makeMetamericPair(const SpectralCurve& illuminant, const MetamerDesign& design = {});

// The table in prisme's spectrum file format with the given header comment lines.
std::string spectrumFileText(const std::vector<double>& nm, const std::vector<double>& values,
                             const std::vector<std::string>& comments);

}  // namespace prisme::analysis
