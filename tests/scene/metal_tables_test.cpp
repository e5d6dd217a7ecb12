// The measured conductor tables in spectra/metal_*.spd, checked through the quantity a
// renderer shows: the normal-incidence reflectance R = ((n-1)² + k²) / ((n+1)² + k²).
#include <gtest/gtest.h>

#include <string>

#include "scene/index_value.h"
#include "scene/material_value.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

double normalReflectance(const MetalIndex& m, double nm) {
  double n = m.eta->eval(nm), k = m.k->eval(nm);
  return (sqr(n - 1.0) + sqr(k)) / (sqr(n + 1.0) + sqr(k));
}

MetalIndex metal(const char* name) {
  std::optional<MetalIndex> m = metalIndex(name);
  if (!m) throw std::runtime_error(std::string("no metal ") + name);
  return *m;
}

TEST(MetalTables, HeadersColumnsAndRange) {
  for (const char* table : {"metal_au", "metal_ag", "metal_cu", "metal_al"}) {
    const SpectrumTable& t = embeddedTable(table);
    EXPECT_TRUE(t.header.count("source")) << table;
    EXPECT_EQ(t.header.at("units"), "dimensionless (n, k)") << table;
    EXPECT_EQ(t.header.at("kind"), "ior") << table;
    ASSERT_EQ(t.columnNames, (std::vector<std::string>{"n", "k"})) << table;
    // The whole band any representation samples, UV included, is measured, not extrapolated.
    EXPECT_LE(t.wavelengths.front(), kLambdaMinUv) << table;
    EXPECT_GE(t.wavelengths.back(), kLambdaMax) << table;
    for (size_t i = 0; i < t.wavelengths.size(); ++i) {
      EXPECT_GT(t.column("n")[i], 0.0) << table << " row " << i;
      EXPECT_GE(t.column("k")[i], 0.0) << table << " row " << i;
      if (i > 0) {
        EXPECT_GT(t.wavelengths[i], t.wavelengths[i - 1]) << table << " row " << i;
      }
    }
  }
}

// Figures checked, and where they come from:
//  - gold: the blue-absorbing, red-reflecting metal. Johnson & Christy's rows give R = 0.408 at
//    450.9 nm (2.75 eV: n 1.38, k 1.914), 0.447 at 495.9 nm and 0.971 at 704.5 nm; the usual
//    summary "about 0.4-0.47 in the blue, above 0.95 in the red" is what is asserted.
//  - silver: R > 0.9 from 400 nm to the infrared, and the plasma edge near 320 nm where silver
//    is almost transparent (J&C at 3.87 eV, 320.4 nm: n 0.81, k 0.392, R = 0.055).
//  - copper: R about 0.6 at 500 nm (J&C: 0.576 at 495.9 nm, 0.591 at 520.9 nm) and > 0.9 in the
//    red (0.956 at 704.5 nm).
//  - aluminium: R about 0.9 across the visible; bare aluminium mirror specifications quote
//    91.8 % at 500 nm, 91.5 % at 550 nm, 91.1 % at 600 nm (RMI), and Rakić's table gives 0.918
//    at 516.6 nm; the interband absorption at 1.5 eV dips it to about 0.86 near 815 nm.
TEST(MetalTables, NormalIncidenceReflectanceMatchesPublishedValues) {
  MetalIndex au = metal("gold"), ag = metal("silver"), cu = metal("copper"), al = metal("al");

  EXPECT_NEAR(normalReflectance(au, 450.0), 0.43, 0.05);
  EXPECT_NEAR(normalReflectance(au, 495.9), 0.447, 0.005);
  EXPECT_GT(normalReflectance(au, 700.0), 0.95);
  EXPECT_LT(normalReflectance(au, 700.0), 0.99);
  // Monotonic rise through the absorption edge: what makes gold yellow.
  for (double nm = 500.0; nm < 700.0; nm += 10.0)
    EXPECT_LT(normalReflectance(au, nm), normalReflectance(au, nm + 10.0)) << nm;

  for (double nm = 450.0; nm <= 830.0; nm += 10.0) EXPECT_GT(normalReflectance(ag, nm), 0.9) << nm;
  EXPECT_NEAR(normalReflectance(ag, 1239.84193 / 3.87), 0.055, 0.005);

  EXPECT_NEAR(normalReflectance(cu, 500.0), 0.6, 0.04);
  EXPECT_GT(normalReflectance(cu, 700.0), 0.9);
  // Copper is redder than gold: its edge is later, so at 550 nm it reflects less.
  EXPECT_LT(normalReflectance(cu, 550.0), normalReflectance(au, 550.0));

  for (double nm = 400.0; nm <= 700.0; nm += 10.0) {
    EXPECT_GT(normalReflectance(al, nm), 0.88) << nm;
    EXPECT_LT(normalReflectance(al, nm), 0.94) << nm;
  }
  EXPECT_NEAR(normalReflectance(al, 550.0), 0.915, 0.01);
  EXPECT_LT(normalReflectance(al, 815.7), 0.875);
}

}  // namespace
}  // namespace prisme
