// A white furnace per material: a sphere of an albedo-1 material inside a uniform
// environment never comes out brighter than the environment, in every representation,
// and never produces NaN or Inf.
#include <gtest/gtest.h>

#include "integrator_test_scenes.h"
#include "integrators/render.h"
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

}  // namespace
}  // namespace prisme
