// Spectral textures through the whole render path: a lit Lambert plane whose spectral texels
// all hold one measured curve renders as that curve given as a constant kd, in every
// representation, with the same samples (so to float rounding, not only within noise).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "../textures/spectral_texture_files.h"
#include "../textures/texture_files.h"
#include "integrators/render.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

// A 2 x 2 quad facing the camera under a unit environment and a D65 area light, so that the
// spectrum of the light is not flat.
std::string scene(const std::string& kd) {
  return R"({
  "camera": {"position": [0, 0, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": [20, 20]},
  "render": {"spp": 8, "max_depth": 3, "seed": 11},
  "materials": {"m": {"type": "lambert", "kd": )" +
         kd + R"(}},
  "shapes": [
    {"type": "quad", "material": "m", "vertices": [[1, -1, 0], [-1, -1, 0], [-1, 1, 0], [1, 1, 0]]},
    {"type": "quad", "vertices": [[-1, 3, -3], [1, 3, -3], [1, 3, -1], [-1, 3, -1]],
     "emission": {"spectrum": "d65", "scale": 2}}
  ],
  "lights": [{"type": "environment", "radiance": 0.3}]
})";
}

// A saturated curve on 10 nm knots from 380 to 780 nm, with a narrow peak at 600 nm.
std::vector<double> knots() {
  std::vector<double> nm;
  for (int x = 380; x <= 780; x += 10) nm.push_back(x);
  return nm;
}
float reflectance(double nm) {
  return static_cast<float>(0.05 + 0.4 * std::exp(-0.5 * std::pow((nm - 460.0) / 30.0, 2)) +
                            0.5 * std::exp(-0.5 * std::pow((nm - 600.0) / 12.0, 2)));
}

class SpectralTextureRender : public ::testing::TestWithParam<const char*> {};

TEST_P(SpectralTextureRender, UniformSpectralTextureRendersAsItsCurveAsAConstant) {
  auto dir = testing::textureTestDir();
  const std::vector<double> nm = knots();
  std::vector<float> texel;
  std::ostringstream table;
  table.precision(9);
  table << "[";
  for (size_t i = 0; i < nm.size(); ++i) {
    texel.push_back(reflectance(nm[i]));
    table << (i ? ", " : "") << "[" << nm[i] << ", " << static_cast<double>(texel.back()) << "]";
  }
  table << "]";
  testing::writeSpectralExr(dir / "s.exr", 3, 2, testing::reflectiveChannels(nm),
                            std::vector<std::vector<float>>(6, texel));
  const std::string file = (dir / "scene.json").string();
  RenderOptions o;
  o.representation = GetParam();
  RenderResult textured = render(parseScene(scene(R"({"texture": "s.exr"})"), file), o);
  RenderResult constant = render(parseScene(scene(table.str()), file), o);
  ASSERT_EQ(textured.stats.nonFiniteSamples, 0u);
  double worst = 0.0, brightest = 0.0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      Vec3d a = textured.film.xyz(x, y), b = constant.film.xyz(x, y);
      brightest = std::max(brightest, b.y);
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / (1e-3 + b[i]));
    }
  EXPECT_GT(brightest, 0.05) << "the plane must be lit for the comparison to mean anything";
  EXPECT_LT(worst, 1e-4) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Representations, SpectralTextureRender,
                         ::testing::Values("full:5", "hero:4", "meyer", "rgb"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string n = param.param;
                           for (char& c : n)
                             if (c == ':') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace prisme
