// Meyer's four-sample representation: the derived weights, their error on the spectra
// they were fitted to and on spectra outside the fit, and the choice of the fit's exact
// constraint. Every figure is against the CIE 015 summation at the tables' 5 nm interval
// (the reference `prisme compare` uses), in CIELAB relative to the illuminant's white.
#include <gtest/gtest.h>

#include "spectral/cie.h"
#include "spectral/ciede2000.h"
#include "spectral/colorimetry.h"
#include "spectral/meyer_representation.h"
#include "spectral/rgb_upsampling.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

class Gaussian final : public SpectralCurve {
 public:
  Gaussian(double mu, double sigma, double base) : mu_(mu), sigma_(sigma), base_(base) {}
  double eval(double nm) const override {
    return base_ + (1.0 - base_) * std::exp(-0.5 * sqr((nm - mu_) / sigma_));
  }
  std::string describe() const override { return "gaussian"; }
  double maxValue() const override { return 1.0; }

 private:
  double mu_, sigma_, base_;
};

std::vector<CurvePtr> tcs(int first, int last) {
  std::vector<CurvePtr> out;
  for (int t = first; t <= last; ++t)
    out.push_back(namedSpectrum((t < 10 ? "tcs0" : "tcs") + std::to_string(t)));
  return out;
}

std::vector<CurvePtr> gaussians() {
  std::vector<CurvePtr> out;
  for (double mu = 420; mu <= 680; mu += 20)
    for (double sigma : {40.0, 80.0}) out.push_back(std::make_shared<Gaussian>(mu, sigma, 0.1));
  return out;
}

// The 24 colours of a Macbeth-like chart: the commonly quoted 8-bit sRGB values of the
// ColorChecker Classic (D. Pascale, "RGB coordinates of the Macbeth ColorChecker",
// BabelColor 2006), decoded to linear Rec.709 and upsampled as scenes upsample RGB
// (Jakob & Hanika 2019).
std::vector<CurvePtr> macbethLike() {
  const int srgb[24][3] = {{115, 82, 68},   {194, 150, 130}, {98, 122, 157},  {87, 108, 67},
                           {133, 128, 177}, {103, 189, 170}, {214, 126, 44},  {80, 91, 166},
                           {193, 90, 99},   {94, 60, 108},   {157, 188, 64},  {224, 163, 46},
                           {56, 61, 150},   {70, 148, 73},   {175, 54, 60},   {231, 199, 31},
                           {187, 86, 149},  {8, 133, 161},   {243, 243, 242}, {200, 200, 200},
                           {160, 160, 160}, {122, 122, 121}, {85, 85, 85},    {52, 52, 52}};
  auto decode = [](int v) {
    double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  std::vector<CurvePtr> out;
  for (const auto& c : srgb)
    out.push_back(
        std::make_shared<RgbAlbedoCurve>(Vec3d(decode(c[0]), decode(c[1]), decode(c[2]))));
  return out;
}

struct Errors {
  double mean = 0.0, max = 0.0;
};

// dE2000 of the four samples through weights `w` against the CIE summation, for each
// reflectance under the illuminant. Both sides normalised by their own perfect white, as
// a renderer's exposure would be.
Errors meyerErrors(const MeyerWeights& w, const std::vector<CurvePtr>& reflectances,
                   const SpectralCurve& light) {
  auto through = [&](const SpectralCurve& r) {
    Vec3d xyz(0.0);
    for (int row = 0; row < 3; ++row)
      for (int k = 0; k < 4; ++k)
        xyz[row] += w.toXyz[row][k] * r.eval(w.nm[k]) * light.eval(w.nm[k]);
    return xyz;
  };
  ConstantCurve one(1.0);
  Vec3d white = reflectanceToXyz(one, light, cie1931(), 5.0);
  double meyerWhiteY = through(one).y;
  Errors e;
  for (const CurvePtr& r : reflectances) {
    Vec3d got = through(*r) / meyerWhiteY;
    double de =
        color::deltaE2000(color::xyzToLab(got, white),
                          color::xyzToLab(reflectanceToXyz(*r, light, cie1931(), 5.0), white));
    e.mean += de / reflectances.size();
    e.max = std::max(e.max, de);
  }
  return e;
}

// The colour a perfect white comes out with under the light: dE2000 from the white.
double whiteError(const MeyerWeights& w, const SpectralCurve& light) {
  return meyerErrors(w, {std::make_shared<ConstantCurve>(1.0)}, light).max;
}

TEST(Meyer, PerfectWhiteUnderD65HasTheD65Chromaticity) {
  // The fit's exact constraint (meyer_weights.cpp): a white surface under daylight stays
  // white, whatever its luminance.
  MeyerRepresentation meyer;
  auto wl = meyer.sampleWavelengths(0.5f);
  CurvePtr d65 = namedSpectrum("d65");
  Vec3d white = spectrumToXyz(*d65, cie1931(), 5.0);
  Vec3d got = meyer.toXyz(meyer.project(*d65, CurveRole::Emission, wl) * 0.7f, wl);
  EXPECT_NEAR(got.x / white.x, 0.7, 1e-5);
  EXPECT_NEAR(got.y / white.y, 0.7, 1e-5);
  EXPECT_NEAR(got.z / white.z, 0.7, 1e-5);
}

TEST(Meyer, FlatSpectrumKeepsItsLuminance) {
  // Energy where it is measured (white furnaces, flat emitters): not a constraint of the
  // fit, but held within 0.1% (measured 0.065%); the furnace tests allow 0.2%.
  MeyerRepresentation meyer;
  auto wl = meyer.sampleWavelengths(0.5f);
  EXPECT_NEAR(meyer.toXyz(meyer.project(ConstantCurve(0.7), CurveRole::Emission, wl), wl).y, 0.7,
              1e-3 * 0.7);
}

// The reported matrix (secondary source, unverified; spectral data notes): rows X, Y, Z.
const double kReported[3][4] = {{0.1986, -0.0569, 0.4934, 0.4228},
                                {-0.0034, 0.1856, 0.6770, 0.1998},
                                {0.9632, 0.0931, 0.0806, -0.0791}};

MeyerWeights reportedWeights() {
  MeyerWeights w = meyerWeights();
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k) w.toXyz[r][k] = kReported[r][k];
  return w;
}

TEST(Meyer, DerivedWeightsMatchTheReportedMatrixWeightByWeight) {
  // The reported matrix is normalised differently (rows sum to ~1.058): scale both by
  // their Y row sums. Measured differences of the derived weights (D65 white exact, fitted
  // to the CIE 5 nm summation) from the reported ones, row by row:
  //   X 0.03 0.05 0.05 0.03 | Y 0.03 0.03 0.03 0.02 | Z 0.11 0.02 0.05 0.08.
  // Each weight may move 0.01 past its measured difference: a change of the derivation
  // fails here. (The former 0.15 for every weight let the small ones take any sign.)
  const double measured[3][4] = {
      {0.03, 0.05, 0.05, 0.03}, {0.03, 0.03, 0.03, 0.02}, {0.11, 0.02, 0.05, 0.08}};
  const auto& w = meyerWeights().toXyz;
  double rowSumOurs = w[1][0] + w[1][1] + w[1][2] + w[1][3];
  double rowSumTheirs = kReported[1][0] + kReported[1][1] + kReported[1][2] + kReported[1][3];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k) {
      double ours = w[r][k] / rowSumOurs, theirs = kReported[r][k] / rowSumTheirs;
      std::cout << "row " << r << " column " << k << ": ours " << ours << ", reported " << theirs
                << "\n";
      EXPECT_NEAR(ours, theirs, measured[r][k] + 0.01) << "row " << r << " column " << k;
    }
}

TEST(Meyer, DerivedWeightsReproduceColoursBetterThanTheReportedMatrix) {
  // Where they differ, ours are the better fit on the training spectra and off them.
  MeyerWeights reported = reportedWeights();
  for (const char* ill : {"d65", "a"}) {
    CurvePtr light = namedSpectrum(ill);
    Errors ours = meyerErrors(meyerWeights(), tcs(1, 14), *light);
    Errors theirs = meyerErrors(reported, tcs(1, 14), *light);
    Errors oursM = meyerErrors(meyerWeights(), macbethLike(), *light);
    Errors theirsM = meyerErrors(reported, macbethLike(), *light);
    std::cout << "TCS under " << ill << ": derived " << ours.mean << ", reported " << theirs.mean
              << "; Macbeth-like: derived " << oursM.mean << ", reported " << theirsM.mean << "\n";
    EXPECT_LT(ours.mean, theirs.mean) << ill;
    EXPECT_LT(oursM.mean, theirsM.mean) << ill;
  }
}

void report(const char* what, const Errors& e) {
  std::cout << "meyer " << what << ": mean dE2000 " << e.mean << ", max " << e.max << "\n";
}

TEST(Meyer, ErrorOnTheTrainingSpectraStaysWithinTheDocumentedBounds) {
  // Measured (README): mean 2.9 (E), 2.3 (D65), 2.2 (D50), 2.2 (A); bounds ~10% above.
  const MeyerWeights& w = meyerWeights();
  const std::vector<std::pair<const char*, double>> bounds = {
      {"e", 3.2}, {"d65", 2.5}, {"d50", 2.4}, {"a", 2.5}};
  for (const auto& [ill, bound] : bounds) {
    Errors e = meyerErrors(w, tcs(1, 14), *namedSpectrum(ill));
    report((std::string("TCS01-14 under ") + ill).c_str(), e);
    EXPECT_LE(e.mean, bound) << ill;
  }
}

TEST(Meyer, ErrorOutsideTheFitStaysWithinTheDocumentedBounds) {
  const MeyerWeights& w = meyerWeights();
  struct Case {
    const char* what;
    std::vector<CurvePtr> set;
    const char* light;
    double meanBound, maxBound;
  };
  // Measured mean / max (README); the bounds are about 10% above, so a regression in the
  // derivation fails (it is deterministic).
  const std::vector<Case> cases = {
      {"TCS15 under D65", tcs(15, 15), "d65", 2.0, 2.0},             // 1.84
      {"Gaussians under D65", gaussians(), "d65", 2.6, 6.0},         // 2.35, 5.44
      {"Gaussians under A", gaussians(), "a", 2.9, 7.9},             // 2.66, 7.19
      {"Macbeth-like under D65", macbethLike(), "d65", 1.7, 5.1},    // 1.56, 4.60
      {"Macbeth-like under D50", macbethLike(), "d50", 1.9, 4.0},    // 1.68, 3.62
      {"Macbeth-like under A", macbethLike(), "a", 2.7, 6.0},        // 2.49, 5.40
      {"Macbeth-like under F2", macbethLike(), "f2", 10.5, 19.6},    // 9.53, 17.80
      {"Macbeth-like under F11", macbethLike(), "f11", 16.0, 25.0},  // 14.58, 22.84
      {"TCS01-14 under F2", tcs(1, 14), "f2", 9.0, 18.0},            // 8.17, 16.41
      {"TCS01-14 under F11", tcs(1, 14), "f11", 17.4, 33.0},         // 15.78, 30.07
  };
  for (const Case& c : cases) {
    Errors e = meyerErrors(w, c.set, *namedSpectrum(c.light));
    report(c.what, e);
    EXPECT_LE(e.mean, c.meanBound) << c.what;
    EXPECT_LE(e.max, c.maxBound) << c.what;
  }
}

// The fit's one exact constraint, against the alternatives (meyer_weights.cpp explains the
// choice). Printed for the README; the assertions are the reasons for the choice.
TEST(Meyer, D65WhiteConstraintServesTheCommonCasesBetterThanTheAlternatives) {
  struct Fit {
    const char* name;
    MeyerWeights w;
  };
  const std::vector<Fit> fits = {{"D65 white exact", deriveMeyerWeights(MeyerFit::D65WhiteExact)},
                                 {"flat -> E", deriveMeyerWeights(MeyerFit::FlatToEqualEnergy)},
                                 {"unconstrained", deriveMeyerWeights(MeyerFit::Unconstrained)}};
  auto mean = [](const MeyerWeights& w, const std::vector<CurvePtr>& set, const char* ill) {
    return meyerErrors(w, set, *namedSpectrum(ill)).mean;
  };
  for (const Fit& f : fits) {
    std::cout << f.name << ":";
    for (const char* ill : {"e", "d65", "a", "f2", "f11"})
      std::cout << " TCS/" << ill << " " << mean(f.w, tcs(1, 14), ill);
    for (const char* ill : {"d65", "a", "f2", "f11"})
      std::cout << " macbeth/" << ill << " " << mean(f.w, macbethLike(), ill);
    std::cout << " gauss/d65 " << mean(f.w, gaussians(), "d65");
    for (const char* ill : {"e", "d65", "a"})
      std::cout << " white/" << ill << " " << whiteError(f.w, *namedSpectrum(ill));
    std::cout << "\n";
  }
  const MeyerWeights &d65 = fits[0].w, &flat = fits[1].w, &free = fits[2].w;
  EXPECT_TRUE(kMeyerFit == MeyerFit::D65WhiteExact);
  // A white surface under daylight stays white; with the flat constraint it is 7.9 off,
  // unconstrained 1.4.
  EXPECT_LT(whiteError(d65, *namedSpectrum("d65")), 1e-6);
  EXPECT_GT(whiteError(flat, *namedSpectrum("d65")), 5.0);
  EXPECT_GT(whiteError(free, *namedSpectrum("d65")), 1.0);
  // Colours under the illuminants scenes mostly use, on and off the training set: better
  // than the flat constraint by 1.4-2.3 dE2000, and no worse than the unconstrained fit.
  for (const char* ill : {"d65", "a"}) {
    EXPECT_LT(mean(d65, tcs(1, 14), ill), mean(flat, tcs(1, 14), ill) - 1.0) << ill;
    EXPECT_LT(mean(d65, macbethLike(), ill), mean(flat, macbethLike(), ill) - 1.0) << ill;
    EXPECT_LT(mean(d65, tcs(1, 14), ill), mean(free, tcs(1, 14), ill) + 0.1) << ill;
    EXPECT_LT(mean(d65, macbethLike(), ill), mean(free, macbethLike(), ill) + 0.1) << ill;
  }
  EXPECT_LT(mean(d65, gaussians(), "d65"), mean(flat, gaussians(), "d65") - 1.0);
  // What it gives up: flat spectra (equal-energy light) and the F2 lamp fare worse.
  EXPECT_GT(mean(d65, tcs(1, 14), "e"), mean(flat, tcs(1, 14), "e"));
  EXPECT_GT(mean(d65, macbethLike(), "f2"), mean(flat, macbethLike(), "f2"));
}

}  // namespace
}  // namespace prisme
