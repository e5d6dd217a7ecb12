// A white furnace per material: a sphere of an albedo-1 material inside a uniform
// environment never comes out brighter than the environment, in every representation,
// and never produces NaN or Inf.
#include <gtest/gtest.h>

#include "integrator_test_scenes.h"
#include "integrators/render.h"
#include "scene/scene_loader.h"
#include "spectral/dispersion.h"

namespace prisme {
namespace {

CurvePtr constant(double v) {
  return std::make_shared<ConstantCurve>(v);
}

struct Case {
  const char* name;
  MaterialDescription material;
  bool energyConserving = true;  // the lecture's classic Phong is exempt
};

std::vector<Case> cases() {
  std::vector<Case> out;
  auto add = [&](const char* name, MaterialType type, auto&& fill, bool conserving = true) {
    MaterialDescription m;
    m.name = name;
    m.type = type;
    fill(m);
    out.push_back({name, m, conserving});
  };
  add("lambert", MaterialType::Lambert, [](MaterialDescription& m) { m.kd = constant(1.0); });
  add("phong", MaterialType::Phong, [](MaterialDescription& m) {
    m.kd = constant(0.5);
    m.ks = constant(0.5);
    m.exponent = 20;
  });
  add("phong_sharp", MaterialType::Phong, [](MaterialDescription& m) {
    m.kd = constant(0.0);
    m.ks = constant(1.0);
    m.exponent = 1e5f;
  });
  add(
      "phong_classic", MaterialType::PhongClassic,
      [](MaterialDescription& m) {
        m.kd = constant(0.5);
        m.ks = constant(0.5);
        m.exponent = 10;
      },
      false);
  add("blinn_phong", MaterialType::BlinnPhong, [](MaterialDescription& m) {
    m.kd = constant(0.5);
    m.ks = constant(0.5);
    m.exponent = 50;
  });
  add("mirror", MaterialType::Mirror,
      [](MaterialDescription& m) { m.reflectance = constant(1.0); });
  add("glass", MaterialType::Dielectric, [](MaterialDescription& m) { m.eta = constant(1.5); });
  add("bk7_dispersive", MaterialType::Dielectric, [](MaterialDescription& m) {
    m.eta = glassBk7();
    m.dispersive = true;
  });
  add("conductor", MaterialType::Conductor, [](MaterialDescription& m) {
    m.eta = constant(0.2);
    m.k = constant(3.0);
  });
  for (float alpha : {0.0f, 0.05f, 0.5f, 2.0f})
    add(alpha == 0.0f ? "cook_torrance_smooth" : "cook_torrance", MaterialType::CookTorrance,
        [alpha](MaterialDescription& m) {
          m.kd = constant(0.0);
          m.ks = constant(1.0);
          m.alphaX = m.alphaY = alpha;
          m.fresnel = MaterialDescription::Fresnel::One;
        });
  add("cook_torrance_aniso", MaterialType::CookTorrance, [](MaterialDescription& m) {
    m.kd = constant(0.3);
    m.ks = constant(0.7);
    m.alphaX = 0.05f;
    m.alphaY = 0.6f;
  });
  for (float alpha : {0.05f, 0.5f, 2.0f})
    add("cook_torrance_ggx", MaterialType::CookTorrance, [alpha](MaterialDescription& m) {
      m.kd = constant(0.0);
      m.ks = constant(1.0);
      m.alphaX = m.alphaY = alpha;
      m.fresnel = MaterialDescription::Fresnel::One;
      m.distribution = MaterialDescription::Distribution::Ggx;
    });
  add("cook_torrance_ggx_aniso_gold", MaterialType::CookTorrance, [](MaterialDescription& m) {
    m.kd = constant(0.0);
    m.ks = constant(1.0);
    m.alphaX = 0.05f;
    m.alphaY = 0.6f;
    m.fresnel = MaterialDescription::Fresnel::Conductor;
    m.eta = constant(0.2);
    m.k = constant(3.0);
    m.distribution = MaterialDescription::Distribution::Ggx;
  });
  // Rough glass: two-sided, lit through its surface, 1/η² in and η² out like smooth glass.
  using D = MaterialDescription::Distribution;
  struct Rough {
    const char* name;
    float alpha;
    D ndf;
  };
  // A named Rough, not structured bindings: clang 14 (the sanitizer build) cannot capture
  // those.
  for (const Rough& r :
       {Rough{"rough_glass_ggx_0.02", 0.02f, D::Ggx}, Rough{"rough_glass_ggx_0.3", 0.3f, D::Ggx},
        Rough{"rough_glass_ggx_1", 1.0f, D::Ggx},
        Rough{"rough_glass_beckmann_0.3", 0.3f, D::Beckmann}})
    add(r.name, MaterialType::Dielectric, [r](MaterialDescription& m) {
      m.eta = constant(1.5);
      m.alphaX = m.alphaY = r.alpha;
      m.rough = true;
      m.distribution = r.ndf;
    });
  add("rough_glass_aniso", MaterialType::Dielectric, [](MaterialDescription& m) {
    m.eta = constant(1.5);
    m.alphaX = 0.05f;
    m.alphaY = 0.5f;
    m.rough = true;
    m.distribution = D::Ggx;
  });
  add("rough_bk7_dispersive", MaterialType::Dielectric, [](MaterialDescription& m) {
    m.eta = glassBk7();
    m.dispersive = true;
    m.alphaX = m.alphaY = 0.2f;
    m.rough = true;
    m.distribution = D::Ggx;
  });
  add("ward_gmd", MaterialType::Ward, [](MaterialDescription& m) {
    m.kd = constant(0.2);
    m.ks = constant(0.8);
    m.alphaX = 0.1f;
    m.alphaY = 0.4f;
  });
  return out;
}

SceneDescription furnace(const MaterialDescription& material) {
  SceneDescription s = testing::sphereFurnace(material, 20, 30.0f);
  s.render.spp = 24;
  s.render.maxDepth = 32;  // glass needs many bounces to let all light out again
  return s;
}

TEST(MaterialFurnace, NoMaterialBrightensAUniformEnvironmentInAnyRepresentation) {
  for (const Case& c : cases())
    for (const char* repr : {"rgb", "meyer", "hero:4", "full:10"}) {
      SceneDescription s = furnace(c.material);
      RenderOptions o;
      o.representation = repr;
      RenderResult r = render(s, o);
      EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << c.name << " " << repr;
      double sum = 0.0, sum2 = 0.0, worst = 0.0;
      int n = 0;
      for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) {
          double v = r.film.xyz(x, y).y;
          ASSERT_TRUE(std::isfinite(v)) << c.name << " " << repr;
          sum += v;
          sum2 += v * v;
          worst = std::max(worst, v);
          ++n;
        }
      double mean = sum / n, stderror = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1));
      if (c.energyConserving) {
        EXPECT_LE(mean, 1.0 + 5.0 * stderror + 2e-3)
            << c.name << " in " << repr << " brightens the furnace: mean Y " << mean;
      }
      // Lossless materials must not darken it either: the furnace then checks the
      // estimator's weights (1/eta² in and out of glass, mirror weights) both ways.
      std::string name = c.name;
      if (name == "lambert" || name == "mirror" || name == "glass" || name == "bk7_dispersive") {
        EXPECT_GE(mean, 1.0 - 5.0 * stderror - 2e-3)
            << c.name << " in " << repr << " darkens the furnace: mean Y " << mean;
      }
      // Nearly smooth rough glass comes close to the smooth value: its single-scattering
      // facets lose about 1% here (0.989-0.994 over seeds 1-3 in every representation with
      // roulette off: light crosses the sphere's grazing rim many times).
      if (name == "rough_glass_ggx_0.02") {
        EXPECT_GE(mean, 0.98 - 5.0 * stderror)
            << c.name << " in " << repr << " darkens the furnace: mean Y " << mean;
      }
    }
}

// A mix of a one-sided model with a transmissive one (a Lambert or mirror layer over glass):
// the integrator keeps a transmissive BSDF's frame as the geometry has it, so the one-sided
// part once saw every back-side hit as black. Lossless parts keep the furnace at exactly 1,
// inside the sphere and on a quad seen from behind.
TEST(MaterialFurnace, MixesOfGlassWithOneSidedModelsNeitherDarkenNorBrighten) {
  const std::string sphere = R"({"type": "sphere", "radius": 1, "material": "m"})";
  // Seen from behind: the camera is at z = -4, the quad faces +z.
  const std::string backQuad =
      R"({"type": "quad", "vertices": [[-5, -5, 0], [5, -5, 0], [5, 5, 0], [-5, 5, 0]],
          "material": "m"})";
  // The quad is a single interface: seen from behind, the camera is on the glass side, where
  // transmitted radiance is eta^2 = 2.25 times brighter; the glass's share is kept small.
  struct Mix {
    std::string materials, shape;
    const char* weight;
  };
  const Mix mixes[] = {
      {R"("a": {"type": "mirror"}, "b": {"type": "dielectric", "eta": 1.5})", sphere, "0.5"},
      {R"("a": {"type": "lambert", "kd": 1}, "b": {"type": "dielectric", "eta": 1.5})", sphere,
       "0.5"},
      {R"("a": {"type": "lambert", "kd": 1}, "b": {"type": "dielectric", "eta": 1.5})", backQuad,
       "0.99"}};
  for (const Mix& mix : mixes)
    for (const char* repr : {"rgb", "hero:4"}) {
      const std::string text = R"({"camera": {"position": [0, 0, -4], "look_at": [0, 0, 0],
          "fov": 30, "resolution": [16, 16]}, "render": {"spp": 32, "max_depth": 64},
          "materials": {)" + mix.materials +
                               R"(, "m": {"type": "mix", "materials": ["a", "b"], "weight": )" +
                               mix.weight + R"(}},
          "shapes": [)" + mix.shape +
                               R"(], "lights": [{"type": "environment", "radiance": 1}]})";
      SceneDescription s = parseScene(text, "mix_furnace.json");
      RenderOptions o;
      o.representation = repr;
      RenderResult r = render(s, o);
      EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << mix.materials << " " << repr;
      double sum = 0.0, lowest = 1e9;
      for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
          sum += r.film.xyz(x, y).y;
          lowest = std::min(lowest, r.film.xyz(x, y).y);
        }
      // Before, the sphere's mean was 0.83 and the quad's 0.002.
      EXPECT_NEAR(sum / 256.0, 1.0, 0.02) << mix.materials << " " << mix.shape << " " << repr;
      EXPECT_GT(lowest, 0.8) << mix.materials << " " << mix.shape << " " << repr;
    }
}

}  // namespace
}  // namespace prisme
