// The wavelength range a render simulates follows the scene: full:STEP spends bins below
// 360 nm only when a light emits there and a material responds there.
#include <gtest/gtest.h>

#include "geometry/shapes.h"
#include "integrators/render.h"

namespace prisme {
namespace {

// A Lambert plane under a point light of constant intensity 100 (11% of a flat
// spectrum's 300-830 nm power lies below 360 nm).
SceneDescription flatLitPlane() {
  SceneDescription s;
  s.file = "<flat light>";
  s.camera.position = Vec3(0, 3, 0);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.up = Vec3(0, 0, 1);
  s.camera.width = s.camera.height = 4;
  MaterialDescription m;
  m.kd = std::make_shared<ConstantCurve>(0.5);
  s.materials.push_back(m);
  ShapeDescription plane;
  plane.mesh = makeQuad(Vec3(-1, 0, -1), Vec3(1, 0, -1), Vec3(1, 0, 1), Vec3(-1, 0, 1));
  plane.material = 0;
  s.shapes.push_back(plane);
  LightDescription light;
  light.position = Vec3(0, 1, 0);
  light.spectrum = std::make_shared<ConstantCurve>(100.0);
  s.lights.push_back(light);
  s.hasUvLight = true;  // as the loader finds for a constant spectrum
  s.render.spp = 1;
  return s;
}

TEST(SpectralRange, AFlatLightOverReflectingMaterialsKeeps95BinsFrom360nm) {
  RenderOptions o;
  o.representation = "full:5";
  RenderResult r = render(flatLitPlane(), o);
  ASSERT_EQ(r.wavelengths.size(), 95u);
  EXPECT_FLOAT_EQ(r.wavelengths.front(), 360.0f);
  EXPECT_FLOAT_EQ(r.wavelengths.back(), 830.0f);
}

TEST(SpectralRange, AUvResponseUnderAUvLightExtendsTheRangeTo300nm) {
  SceneDescription s = flatLitPlane();
  s.hasUvResponse = true;
  RenderOptions o;
  o.representation = "full:5";
  RenderResult r = render(s, o);
  ASSERT_EQ(r.wavelengths.size(), 107u);
  EXPECT_FLOAT_EQ(r.wavelengths.front(), 300.0f);
  // A response without UV light does not.
  s.hasUvLight = false;
  EXPECT_EQ(render(s, o).wavelengths.size(), 95u);
}

}  // namespace
}  // namespace prisme
