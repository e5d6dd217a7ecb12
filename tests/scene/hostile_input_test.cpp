// Scenes whose numbers pass a check as doubles but would break the renderer as floats, tables
// that go wrong between whole nanometres, and sizes that would take minutes or all memory:
// each must give a located error. (Loading time against size: benchmarks/input_scaling.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/scene_error.h"
#include "core/error.h"
#include "scene/scene_loader.h"
#include "spectral/curve_checks.h"
#include "spectral/spectral_curve.h"

namespace prisme {
namespace {

const std::string kSceneFile = std::string(PRISME_SOURCE_DIR) + "/scenes/tests/inline.json";

std::string error(const std::string& text) {
  return testing::sceneErrorOf(text, kSceneFile);
}

std::string withCamera(const std::string& camera, const std::string& rest = "") {
  return "{\"camera\": " + camera + (rest.empty() ? "" : ", " + rest) + "}";
}

using testing::contains;

TEST(HostileFloats, CameraFarBeyondTheCoordinateBoundIsRefusedForThatReason) {
  std::string e = error(withCamera(R"({"position": [6e30, 0, 0], "look_at": [0, 0, 0]})"));
  EXPECT_TRUE(contains(e, "inline.json:1:26: error: coordinate 6e+30 of 'position' is beyond"))
      << e;
  e = error(withCamera(R"({"position": [0, 0, 0], "look_at": [3e38, 3e38, 3e38]})"));
  EXPECT_TRUE(contains(e, "coordinate 3e+38 of 'look_at'")) << e;
}

TEST(HostileFloats, HugeDirectionComponentsAreNormalisedNotOverflowed) {
  SceneDescription s =
      parseScene(withCamera(R"({"direction": [3e38, 0, 3e38], "up": [0, 1e38, 0]})",
                            R"("lights": [{"type": "directional", "direction": [0, -1e300, 1e300],
                                "irradiance": 1}])"),
                 kSceneFile);
  Vec3 view = glm::normalize(s.camera.lookAt - s.camera.position);
  EXPECT_NEAR(view.x, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(view.z, std::sqrt(0.5f), 1e-6f);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_NEAR(s.lights[0].direction.y, -std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(glm::length(s.lights[0].direction), 1.0f, 1e-6f);
}

TEST(HostileFloats, ViewDirectionFromAPositionFarFromTheOriginIsNotLostToRounding) {
  SceneDescription s =
      parseScene(withCamera(R"({"position": [1e12, 0, 0], "direction": [0, 0, 1]})"), kSceneFile);
  Vec3 view = glm::normalize(s.camera.lookAt - s.camera.position);
  EXPECT_NEAR(view.z, 1.0f, 1e-5f);
}

TEST(HostileFloats, ZeroDirectionIsLocated) {
  EXPECT_TRUE(contains(error(withCamera(R"({"direction": [0, 0, 0]})")),
                       "inline.json:1:26: error: 'direction' must be a non-zero direction"));
}

TEST(HostileFloats, TransformTakingAShapeBeyondTheBoundIsLocatedAtTheTransform) {
  std::string e = error(withCamera(R"({"fov": 40})", R"("shapes": [{"type": "sphere",
      "radius": 1, "emission": {"spectrum": 1}, "transform": [{"translate": [5e12, 0, 0]}]}])"));
  EXPECT_TRUE(contains(e, "inline.json:2:62: error: the shape reaches coordinate 5e+12")) << e;
  // A mesh scaled past the bound (a determinant of 1e36 is still regular in float).
  e = error(withCamera(R"({"fov": 40})", R"("shapes": [{"type": "quad", "emission": {"spectrum": 1},
      "vertices": [[0, 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0]], "transform": [{"scale": 1e12}]}])"));
  EXPECT_TRUE(contains(e, "error: the shape reaches coordinate 2e+12")) << e;
}

TEST(HostileFloats, IndexWhoseSquareOverflowsAFloatIsRefused) {
  std::string e = error(
      withCamera(R"({"fov": 40})", R"("materials": {"g": {"type": "dielectric", "eta": 1e20}})"));
  EXPECT_TRUE(contains(e, "eta 1e+20 at 300 nm is out of range")) << e;
  // A conductor's Fresnel term takes the fourth power: 1e10 overflowed into NaN samples.
  for (const char* nk : {R"("eta": 1e10, "k": 1)", R"("eta": 2, "k": 1e10)"}) {
    std::string c = error(withCamera(
        R"({"fov": 40})", std::string(R"("materials": {"g": {"type": "conductor", )") + nk + "}}"));
    EXPECT_TRUE(contains(c, "its fourth power or inverse square does not fit a float")) << c;
  }
  // 1e3 is extreme but fine in float arithmetic.
  EXPECT_EQ(error(withCamera(R"({"fov": 40})",
                             R"("materials": {"g": {"type": "dielectric", "eta": 1e3}})")),
            "no error");
}

// The mirror case: an inverse square that overflows, and an index that is 0 as a float
// although positive as written.
TEST(HostileFloats, IndexWhoseInverseSquareOverflowsOrThatIsZeroAsAFloatIsRefused) {
  for (const char* eta : {"1e-20", "1e-40", "1e-300"}) {
    std::string e = error(withCamera(
        R"({"fov": 40})",
        std::string(R"("materials": {"g": {"type": "dielectric", "eta": )") + eta + "}}"));
    EXPECT_TRUE(contains(e, "at 300 nm is out of range")) << eta << ": " << e;
  }
  std::string conductor = error(withCamera(
      R"({"fov": 40})", R"("materials": {"g": {"type": "conductor", "eta": 1e-300, "k": 3}})"));
  EXPECT_TRUE(contains(conductor, "out of range")) << conductor;
  EXPECT_EQ(error(withCamera(R"({"fov": 40})",
                             R"("materials": {"g": {"type": "dielectric", "eta": 1e-3}})")),
            "no error");
}

TEST(HostileSpectra, TableNegativeBetweenWholeNanometresIsRefused) {
  // The conductor's k (an unbounded spectrum) is not checked entry by entry as a JSON table
  // would be, so the knot at 500.5 nm is found only by checking at the knots.
  PiecewiseLinearCurve dip({300, 500.5, 830}, {1, -0.5, 1}, "dip");
  std::vector<double> at = checkWavelengths(dip);
  bool hasKnot = false;
  for (double nm : at) hasKnot = hasKnot || nm == 500.5;
  EXPECT_TRUE(hasKnot);
  double lowest = 1.0;
  for (double nm : at) lowest = std::min(lowest, dip.eval(nm));
  EXPECT_EQ(lowest, -0.5);  // the 1 nm grid alone sees at worst -0.49...
}

TEST(HostileSpectra, SpectrumFileNegativeOnlyBetweenWholeNanometresIsRefusedInAScene) {
  // The file is 1 at 500 and 501 nm, where the 1 nm grid looks, and -0.5 at its knot at
  // 500.5 nm in between.
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "prisme_dip";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "dip.spd") << "# columns: wavelength_nm value\n300 1\n500 1\n500.5 -0.5\n"
                                    "501 1\n830 1\n";
  std::string e;
  try {
    parseScene(withCamera(R"({"fov": 40})",
                          R"("lights": [{"type": "environment", "radiance": "dip.spd"}])"),
               (dir / "scene.json").string());
  } catch (const Error& err) {
    e = err.what();
  }
  EXPECT_TRUE(contains(e, "spectrum is negative at 500.5 nm (value -0.5)")) << e;
  std::filesystem::remove_all(dir);
}

TEST(HostileSpectra, CauchyExtremumBetweenGridPointsIsChecked) {
  // n = A + B u + C u², u = 1/λ²: vertex at u = -B/(2C).
  double nm = cauchyExtremumNm(-2.0, 0.5);  // u = 2 µm⁻², λ = 707.1 nm
  EXPECT_NEAR(nm, 1e3 / std::sqrt(2.0), 1e-9);
  EXPECT_LT(cauchyExtremumNm(0.01, 0.001), 0.0);  // monotonic
  // A = 1.9, B = -2, C = 0.5: n(707.1 nm) = 1.9 - 4 + 2 = -0.1 at the vertex.
  std::string e = error(withCamera(
      R"({"fov": 40})",
      R"("materials": {"g": {"type": "dielectric", "eta": {"cauchy": [1.9, -2, 0.5]}}})"));
  EXPECT_TRUE(contains(e, "eta must be positive")) << e;
}

TEST(HostileSpectra, BlackbodyAndGaussianStayFiniteAtExtremeParameters) {
  for (double kelvin : {1e-300, 1e-3, 1.0, 5000.0, 1e12, 1e300}) {
    BlackbodyCurve b(kelvin);
    for (double nm : {300.0, 555.0, 830.0}) {
      double x = b.eval(nm);
      EXPECT_TRUE(std::isfinite(x) && x >= 0.0 && x <= 1.0 + 1e-12) << kelvin << " K " << nm;
    }
  }
  // At 5000 K the ratio to the peak is Planck's law divided by its value at Wien's peak.
  BlackbodyCurve sun(5000.0);
  EXPECT_NEAR(sun.eval(500.0),
              BlackbodyCurve::planck(500.0, 5000.0) / BlackbodyCurve::planck(579.5544, 5000.0),
              1e-9);
  GaussianCurve needle(500.0, 1e-200);
  EXPECT_EQ(needle.eval(500.0), 1.0);
  EXPECT_EQ(needle.eval(500.1), 0.0);
}

TEST(HostileSizes, ResolutionBeyondPhysicalMemoryIsRefusedBeforeAllocating) {
  std::string e = error(withCamera(R"({"resolution": [65536, 65536]})"));
  // 65536² pixels x 55 bytes = 236 GB: more than any machine these tests run on.
  EXPECT_TRUE(contains(e, "error: resolution 65536x65536 needs 236 GB for the film")) << e;
  EXPECT_TRUE(contains(e, "; this machine has ")) << e;
}

TEST(HostileSizes, LongMixChainIsRefusedWithoutOverflowingTheStack) {
  // Outermost first, so that the search has to walk the whole chain down from m30000.
  // Streams, not string additions: GCC 12 warns falsely (-Wrestrict) on "literal" + string&&.
  std::ostringstream materials;
  materials << "\"materials\": {";
  for (int i = 30000; i >= 1; --i)
    materials << "\"m" << i << R"(": {"type": "mix", "materials": ["m)" << i - 1
              << R"(", "m0"]}, )";
  materials << R"("m0": {"type": "lambert", "kd": 0.5}})";
  std::string e = error(withCamera(R"({"fov": 40})", materials.str()));
  EXPECT_TRUE(contains(e, "mixes inside one another; at most 16 are supported")) << e;
}

TEST(HostileSizes, MixCycleIsStillReportedWithItsLoop) {
  std::string e = error(withCamera(R"({"fov": 40})", R"("materials": {
      "a": {"type": "mix", "materials": ["b", "x"]}, "b": {"type": "mix", "materials": ["a", "x"]},
      "x": {"type": "lambert", "kd": 0.5}})"));
  EXPECT_TRUE(contains(e, "contains itself: 'a' -> 'b' -> 'a'")) << e;
}

TEST(HostileSemantics, SecondEnvironmentLightIsRefusedAtIt) {
  std::string e = error(withCamera(R"({"fov": 40})", R"("lights": [
      {"type": "environment", "radiance": 1}, {"type": "environment", "radiance": 1}])"));
  EXPECT_TRUE(contains(e, "inline.json:2:47: error: a second environment light")) << e;
}

TEST(HostileSemantics, NulByteInASpectrumPathIsRefused) {
  std::string e = error(withCamera(
      R"({"fov": 40})", R"("materials": {"m": {"type": "lambert", "kd": "a.spd\u0000.txt"}})"));
  EXPECT_TRUE(contains(e, "file name contains a NUL character")) << e;
  EXPECT_TRUE(contains(e, "after 'a.spd'")) << e;
}

// A name longer than the file system allows (ENAMETOOLONG) makes the throwing overloads of
// std::filesystem raise filesystem_error; each site that resolves a name to a file answers
// with a located error instead.
TEST(HostileSemantics, FileNamesTooLongForTheFileSystemAreLocatedErrors) {
  const std::string longName(5000, 'a');
  const std::pair<std::string, std::string> materials[] = {
      {R"({"type": "fluorescent", "matrix": ")" + longName + "\"}", "nor is it a BFC file"},
      {R"({"type": "lambert", "kd": ")" + longName + ".spd\"}", "not found"}};
  for (const auto& [material, says] : materials) {
    std::string e = error(withCamera(R"({"fov": 40})", R"("materials": {"m": )" + material + "}"));
    EXPECT_TRUE(contains(e, "inline.json:1:")) << e.substr(0, 200);
    EXPECT_TRUE(contains(e, says)) << e.substr(0, 200);
  }
  std::string e = error(withCamera(
      R"({"fov": 40})", R"("shapes": [{"type": "obj", "file": ")" + longName + R"(.obj"}])"));
  EXPECT_TRUE(contains(e, "OBJ file 'aaaa")) << e.substr(0, 200);
  EXPECT_TRUE(contains(e, "not found")) << e.substr(0, 200);
}

// A device never ends: reading /dev/zero as a spectrum, matrix or OBJ file once filled memory.
TEST(HostileSemantics, ADeviceNamedAsAFileIsRefusedAtTheName) {
  for (const std::string& material :
       {std::string(R"({"type": "lambert", "kd": "/dev/zero"})"),
        std::string(R"({"type": "fluorescent", "matrix": "/dev/zero"})")}) {
    std::string e = error(withCamera(R"({"fov": 40})", R"("materials": {"m": )" + material + "}"));
    EXPECT_TRUE(contains(e, "it is a device, not a file")) << e;
    EXPECT_TRUE(contains(e, "referenced from")) << e;
  }
  std::string e =
      error(withCamera(R"({"fov": 40})", R"("shapes": [{"type": "obj", "file": "/dev/zero"}])"));
  EXPECT_TRUE(contains(e, "cannot read OBJ file '/dev/zero': it is a device, not a file") &&
              contains(e, "referenced from"))
      << e;
}

TEST(HostileFloats, ASphereRadiusBelowWhatAFloatHoldsIsLocatedAtTheRadius) {
  std::string e = error(withCamera(
      R"({"fov": 40})", R"("shapes": [{"type": "sphere", "radius": 1e-300, "material": "m"}])"));
  EXPECT_TRUE(contains(e, "inline.json:1:65: error: sphere radius 1e-300 is below 1.17549e-38"))
      << e;
}

// Light this strong overflows single precision in the first product: every sample turned NaN
// and the image black. Refused at the value, for each kind of emitter.
TEST(HostileFloats, EmissionBeyondWhatFloatsHoldIsRefusedAtItsScale) {
  std::string e = error(withCamera(R"({"fov": 40})", R"("shapes": [{"type": "quad",
      "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
      "emission": {"spectrum": 1, "scale": 1e39}}])"));
  EXPECT_TRUE(contains(e, "inline.json:3:44: error: emission reaches 1e+39")) << e;
  EXPECT_TRUE(contains(e, "beyond 1e+20")) << e;
  e = error(withCamera(R"({"fov": 40})", R"("lights": [{"type": "point", "position": [0, 1, 0],
      "intensity": 1e38, "scale": 100}])"));
  EXPECT_TRUE(contains(e, "inline.json:2:35: error: point light intensity reaches 1e+40")) << e;
  e = error(withCamera(R"({"fov": 40})",
                       R"("lights": [{"type": "environment", "radiance": {"rgb": [1, 1, 1],
      "scale": 1e39}}])"));
  EXPECT_TRUE(contains(e, "environment light radiance reaches")) << e;
  // 1e20 itself is allowed: the Sun is 2e7.
  EXPECT_EQ(error(withCamera(R"({"fov": 40})", R"("lights": [{"type": "point",
      "position": [0, 1, 0], "intensity": 1e20}])")),
            "no error");
}

// Light this weak flushes to zero in single precision: the image came out black (meyer,
// hero, full) or partly black (rgb) with no word. Refused at the value; 0 stays valid.
TEST(HostileFloats, EmissionTooWeakForFloatsIsRefusedAndZeroIsNot) {
  std::string e = error(
      withCamera(R"({"fov": 40})", R"("lights": [{"type": "environment", "radiance": 1e-38}])"));
  EXPECT_TRUE(contains(e, "environment light radiance peaks at only 1e-38, below 1e-30")) << e;
  e = error(withCamera(R"({"fov": 40})", R"("shapes": [{"type": "quad",
      "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
      "emission": {"spectrum": 1, "scale": 1e-35}}])"));
  EXPECT_TRUE(contains(e, "emission peaks at only 1e-35")) << e;
  EXPECT_EQ(
      error(withCamera(R"({"fov": 40})", R"("lights": [{"type": "environment", "radiance": 0}])")),
      "no error");
  EXPECT_EQ(error(withCamera(R"({"fov": 40})",
                             R"("lights": [{"type": "environment", "radiance": 1e-30}])")),
            "no error");
}

// A vertex normal is a direction: any finite length is normalised in double, as "direction"
// is; the message for a too-long one asked to scale the scene down, which cannot help.
TEST(HostileFloats, VertexNormalsOfAnyFiniteLengthAreNormalised) {
  EXPECT_EQ(
      error(withCamera(R"({"fov": 40})", R"("materials": {"m": {"type": "lambert", "kd": 0.5}},
      "shapes": [{"type": "triangles", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
      "indices": [[0, 1, 2]], "normals": [[0, 0, 1e30], [0, 0, 2], [0, 0, 1e-30]],
      "material": "m"}])")),
      "no error");
}

// Messages that say what is wrong: a fractional index is not "out of range", a seed beyond
// 2^53 shows all its digits, and the spectra offered are those a SPECTRUM may name.
TEST(HostileSemantics, MessagesNameTheActualFault) {
  std::string e = error(withCamera(R"({"fov": 40})", R"("shapes": [{"type": "triangles",
      "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 1.5]]}])"));
  EXPECT_TRUE(contains(e, "vertex index 1.5 is not a whole number")) << e;
  e = error(
      withCamera(R"({"fov": 40})", R"("materials": {"m": {"type": "lambert", "kd": 1.0000001}})"));
  EXPECT_TRUE(contains(e, "kd exceeds 1 at some wavelength (max 1.0000001)")) << e;
  e = error(withCamera(R"({"fov": 40})", R"("render": {"seed": 9007199254740994})"));
  EXPECT_TRUE(contains(e, "seed 9007199254740994 must be a whole number in [0, 2^53]")) << e;
  e = error(
      withCamera(R"({"fov": 40})", R"("materials": {"m": {"type": "lambert", "kd": "tcs16"}})"));
  EXPECT_TRUE(contains(e, "'tcs16' is neither a known spectrum nor a spectrum file")) << e;
  EXPECT_TRUE(contains(e, "tcs15")) << e;
  EXPECT_FALSE(contains(e, "metal_au")) << e;
  EXPECT_FALSE(contains(e, "cie1931_2deg")) << e;
}

// A rotation by any finite angle is a rotation; scales whose product overflows say so.
TEST(HostileFloats, HugeRotationAnglesRotateAndOverflowingScalesSaySo) {
  const std::string sphere = R"("materials": {"m": {"type": "lambert", "kd": 0.5}},
      "shapes": [{"type": "sphere", "radius": 1, "material": "m", "transform": )";
  EXPECT_EQ(error(withCamera(R"({"fov": 40})",
                             sphere + R"([{"rotate": {"axis": [0, 1, 0], "angle": 1e300}}]}])")),
            "no error");
  std::string e = error(withCamera(
      R"({"fov": 40})", sphere + R"([{"scale": [1e10, 1e10, 1e10]}, {"scale": 1e10}]}])"));
  EXPECT_TRUE(contains(e, "the combined transform scales beyond what single precision holds")) << e;
}

// A bow tie's two triangles face opposite ways: half the quad would be seen from its back.
TEST(HostileSemantics, BowTieQuadIsRefusedAtItsVertices) {
  std::string e = error(withCamera(R"({"fov": 40})", R"("shapes": [{"type": "quad",
      "vertices": [[-1, -1, 0], [-1, 1, 0], [1, -1, 0], [1, 1, 0]]}])"));
  EXPECT_TRUE(contains(e, "inline.json:2:19: error: the quad's triangles")) << e;
  EXPECT_TRUE(contains(e, "face opposite ways")) << e;
  EXPECT_EQ(error(withCamera(R"({"fov": 40})", R"("shapes": [{"type": "quad",
      "vertices": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]],
      "emission": {"spectrum": 1}}])")),
            "no error");
}

}  // namespace
}  // namespace prisme
