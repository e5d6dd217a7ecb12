// The render plan, table-driven: every scene shipped in scenes/ with the effects its
// content calls for and the cheapest integrator and representation that simulate them (a
// scene added without a row fails), plus the rules on small scenes of their own.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "integrators/render_plan.h"
#include "scene/pbrt/pbrt_import.h"
#include "scene/scene_description.h"
#include "scene/scene_loader.h"

namespace fs = std::filesystem;

namespace prisme {
namespace {

struct Row {
  const char* scene;  // under scenes/
  const char* effects;
  const char* integrator;
  const char* representation;  // nullptr: the scene is broken on purpose and must not load
};

constexpr Row kScenes[] = {
    {"accuracy/metamer_a.json", "shadows, indirect, spectral", "path", "full:5"},
    {"accuracy/metamer_d65.json", "shadows, indirect, spectral", "path", "full:5"},
    {"accuracy/tcs_a.json", "shadows, indirect, spectral", "path", "full:5"},
    {"accuracy/tcs_d65.json", "shadows, indirect, spectral", "path", "full:5"},
    {"accuracy/tcs_f11.json", "shadows, indirect, spectral", "path", "full:5"},
    {"camera/depth_of_field.json", "shadows, indirect", "path", "rgb"},
    {"cornell_box.json", "shadows, indirect, spectral", "path", "full:5"},
    {"environment/sky.json", "shadows, reflection, indirect", "path", "rgb"},
    {"fluorescence/brightener_sheet.json", "shadows, indirect, fluorescence, spectral, uv", "path",
     "full:5"},
    {"fluorescence/cornell_fluorescent.json", "shadows, indirect, fluorescence, spectral", "path",
     "full:5"},
    {"fluorescence/hidden_pattern.json", "shadows, indirect, fluorescence, spectral, uv", "path",
     "full:5"},
    {"fluorescence/under_a.json", "shadows, indirect, fluorescence, spectral, uv", "path",
     "full:5"},
    {"fluorescence/under_blacklight.json", "shadows, indirect, fluorescence, spectral, uv", "path",
     "full:5"},
    {"fluorescence/under_d65.json", "shadows, indirect, fluorescence, spectral, uv", "path",
     "full:5"},
    {"hard/anisotropic_1000.json", "indirect", "path", "rgb"},
    {"hard/degenerate_mesh.json", "shadows, indirect", "path", "rgb"},
    {"hard/enclosure.json", "shadows, indirect", "path", "rgb"},
    {"hard/enclosure_1e5.json", "shadows, indirect", "path", "rgb"},
    {"hard/enclosure_black.json", "shadows, indirect", "path", "rgb"},
    {"hard/enclosure_f11.json", "shadows, indirect", "path", "rgb"},
    {"hard/enclosure_inverted.json", "shadows, indirect", "path", "rgb"},
    {"hard/enclosure_milli.json", "shadows, indirect", "path", "rgb"},
    {"hard/enclosure_partial_illuminant.json", "shadows, indirect", "path", "rgb"},
    {"hard/glass_eta_1000.json", "reflection, refraction", "whitted", "rgb"},
    {"hard/glass_index_matched.json", "reflection, refraction", "whitted", "rgb"},
    {"hard/glass_total_internal_reflection.json", "reflection, refraction", "whitted", "rgb"},
    {"hard/grazing_light.json", "none", "local", "rgb"},
    {"hard/grazing_view.json", "none", "local", "rgb"},
    {"hard/mirror.json", "reflection", "whitted", "rgb"},
    {"hard/phong_1e6.json", "indirect", "path", "rgb"},
    {"hard/reflectance_one.json", "none", "local", "rgb"},
    {"hard/rough_1e-4.json", "indirect", "path", "rgb"},
    {"hard/rough_1e-6.json", "reflection", "whitted", "rgb"},
    {"illumination/local_vs_whitted.json", "shadows, reflection, refraction, indirect", "path",
     "rgb"},
    {"meshes/ply_and_gltf.json", "shadows, indirect", "path", "rgb"},
    {"pbrt/colour_chart_orbs.pbrt", "shadows, reflection, refraction, indirect, spectral", "path",
     "full:5"},
    {"materials/blinn_phong.json", "shadows, indirect", "path", "rgb"},
    {"materials/cook_torrance_roughness.json", "shadows, indirect, spectral", "path", "full:5"},
    {"materials/glass.json", "shadows, reflection, refraction, indirect, dispersion, spectral",
     "path", "full:5"},
    {"materials/ggx_beckmann.json", "shadows, indirect, spectral", "path", "full:5"},
    {"materials/lambert_kd.json", "shadows, indirect", "path", "rgb"},
    {"materials/metals.json", "shadows, reflection, indirect, spectral", "path", "full:5"},
    {"materials/mix.json", "shadows, indirect, spectral", "path", "full:5"},
    {"materials/phong_classic.json", "shadows, indirect", "path", "rgb"},
    {"materials/phong_n_ks.json", "shadows, indirect", "path", "rgb"},
    {"materials/rough_glass.json", "shadows, reflection, refraction, indirect", "path", "rgb"},
    {"materials/ward_anisotropy.json", "shadows, indirect", "path", "rgb"},
    {"shading/flat_gouraud_phong.json", "shadows, indirect", "local", "rgb"},
    {"shading/mach_bands.json", "none", "local", "rgb"},
    {"shading/quad_diagonal.json", "none", "local", "rgb"},
    {"textures/checker_and_image.json", "shadows, indirect, spectral", "path", "full:5"},
    {"textures/spectral_patches.json", "shadows, indirect, spectral", "path", "full:5"},
    {"tests/bad_obj_index.json", nullptr, nullptr, nullptr},
    {"tests/missing_obj.json", nullptr, nullptr, nullptr},
    {"tests/obj_mesh.json", "none", "local", "rgb"},
};

TEST(RenderPlan, EveryShippedSceneHasTheExpectedEffectsIntegratorAndRepresentation) {
  std::map<std::string, const Row*> rows;
  for (const Row& r : kScenes) rows[r.scene] = &r;
  const fs::path root = fs::path(PRISME_SOURCE_DIR) / "scenes";
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const bool pbrtScene = pbrt::isPbrtPath(entry.path().string());
    if (entry.path().extension() != ".json" && !pbrtScene) continue;
    const std::string rel = fs::relative(entry.path(), root).generic_string();
    auto it = rows.find(rel);
    ASSERT_NE(it, rows.end()) << rel << " has no row in the plan table";
    const Row& row = *it->second;
    if (!row.representation) {
      EXPECT_THROW(loadScene(entry.path().string()), Error) << rel;
      continue;
    }
    std::vector<std::string> importNotes;
    RenderPlan plan = planRender(pbrtScene ? pbrt::loadScene(entry.path().string(), importNotes)
                                           : loadScene(entry.path().string()));
    EXPECT_EQ(describeEffects(plan.effects.found), row.effects) << rel;
    EXPECT_EQ(plan.cheapestIntegrator, row.integrator) << rel;
    EXPECT_EQ(plan.cheapestRepresentation, row.representation) << rel;
    ++checked;
  }
  EXPECT_EQ(checked + 2, static_cast<int>(std::size(kScenes)));
}

SceneDescription scene(const std::string& materials, const std::string& shapes,
                       const std::string& lights, const std::string& render = "{}") {
  return parseScene(R"({"camera": {}, "render": )" + render + R"(, "materials": )" + materials +
                        R"(, "shapes": )" + shapes + R"(, "lights": )" + lights + "}",
                    "<plan>");
}

// In front of the default camera (at the origin, looking along +z), which is outside them.
const char* kSphere = R"([{"type": "sphere", "center": [0, 0, 5], "radius": 1, "material": "m"}])";
const char* kTwoSpheres = R"([{"type": "sphere", "center": [0, 0, 5], "radius": 1, "material": "m"},
                              {"type": "sphere", "center": [3, 0, 5], "radius": 1, "material": "m"}])";
const char* kPointLight = R"([{"type": "point", "position": [0, 5, 0], "intensity": 10}])";

TEST(RenderPlan, ASingleConvexShapeNeedsOnlyTheLocalModelInRgb) {
  RenderPlan p = planRender(
      scene(R"({"m": {"type": "lambert", "kd": [0.8, 0.2, 0.1]}})", kSphere, kPointLight));
  EXPECT_TRUE(p.effects.found.empty()) << describeEffects(p.effects.found);
  EXPECT_EQ(p.integrator, "local");
  EXPECT_EQ(p.representation, "rgb");
  EXPECT_EQ(p.maxDepth, 0);
  EXPECT_TRUE(p.dropped.empty());
}

// An analytic sphere with the camera or a point light inside it is a closed room: it shades
// and lights itself. The plan took it for a convex shape seen from outside and chose the local
// model, which gave half the light of a point light at its centre, and an environment seen
// through walls, with nothing dropped.
TEST(RenderPlan, AnAnalyticSphereSeenFromInsideShadesAndLightsItself) {
  const std::string lambert = R"({"m": {"type": "lambert", "kd": 0.5}})";
  const auto plan = [&](const std::string& camera, const std::string& lights) {
    return planRender(
        parseScene(R"({"camera": )" + camera + R"(, "materials": )" + lambert +
                       R"(, "shapes": [{"type": "sphere", "radius": 1, "material": "m"}])" +
                       R"(, "lights": )" + lights + "}",
                   "<plan>"));
  };
  const std::string inside = R"({"position": [0, 0, 0], "direction": [0, 0, 1]})";
  const std::string outside = R"({"position": [0, 0, -5], "look_at": [0, 0, 0]})";
  const std::string centreLight = R"([{"type": "point", "position": [0, 0, 0], "intensity": 1}])";
  const std::string sky = R"([{"type": "environment", "radiance": 1}])";
  for (const auto& [camera, lights] :
       {std::pair{inside, centreLight}, std::pair{inside, sky}, std::pair{outside, centreLight}}) {
    RenderPlan p = plan(camera, lights);
    EXPECT_EQ(describeEffects(p.effects.found), "shadows, indirect") << camera << lights;
    EXPECT_EQ(p.integrator, "path");
  }
  EXPECT_EQ(plan(outside, kPointLight).integrator, "local");
}

// A tessellated sphere bounds a convex solid as the analytic one does: seen from outside it
// can neither shade nor light itself, and the lecture's Gouraud shading keeps the local model.
// From inside (the camera or a point light within it), it sees itself. An open convex cap
// (a hemisphere bowl) is not closed: its inside can light itself.
TEST(RenderPlan, AClosedConvexMeshSeenFromOutsideNeedsOnlyTheLocalModel) {
  const char* material = R"({"m": {"type": "lambert", "kd": [0.8, 0.2, 0.1]}})";
  const char* tessellated = R"([{"type": "sphere", "radius": 1, "tessellation": 12,
                                  "shading": "gouraud", "material": "m"}])";
  const auto withCamera = [](SceneDescription s) {
    s.camera.position = Vec3(0, 0, -5);  // the default, the origin, is inside them
    return s;
  };
  RenderPlan outside = planRender(withCamera(scene(material, tessellated, kPointLight)));
  EXPECT_TRUE(outside.effects.found.empty()) << planReport(outside);
  EXPECT_EQ(outside.integrator, "local");
  RenderPlan lit = planRender(withCamera(scene(
      material, tessellated, R"([{"type": "point", "position": [0, 0.2, 0], "intensity": 10}])")));
  EXPECT_TRUE(lit.effects.found.has(Effect::IndirectLight)) << planReport(lit);
  EXPECT_EQ(lit.integrator, "path");
  // The path tracer shades the Gouraud mesh per hit: the plan says so under "dropped".
  EXPECT_NE(planReport(lit).find("dropped:        gouraud shading (path: shaded per hit"),
            std::string::npos)
      << planReport(lit);
  EXPECT_EQ(planReport(outside).find("gouraud"), std::string::npos) << planReport(outside);
  TriangleMesh cap;  // four faces of a square pyramid, the base left open
  cap.positions = {Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(-1, 0, 0), Vec3(0, 0, -1), Vec3(0, -1, 0)};
  cap.indices = {glm::uvec3(0, 1, 4), glm::uvec3(1, 2, 4), glm::uvec3(2, 3, 4),
                 glm::uvec3(3, 0, 4)};
  SceneDescription open = withCamera(scene(material, "[]", kPointLight));
  ShapeDescription shape;
  shape.mesh = cap;
  shape.material = 0;
  open.shapes.push_back(shape);
  EXPECT_TRUE(planRender(open).effects.found.has(Effect::IndirectLight))
      << planReport(planRender(open));
  // Closed with a fifth face over the opening (a square pyramid): convex again.
  SceneDescription closed = open;
  closed.shapes[0].mesh.indices.push_back(glm::uvec3(0, 2, 1));
  closed.shapes[0].mesh.indices.push_back(glm::uvec3(0, 3, 2));
  EXPECT_EQ(planRender(closed).integrator, "local") << planReport(planRender(closed));
}

TEST(RenderPlan, ShadowsAndSpecularChainsNeedWhittedAndInterreflectionThePathTracer) {
  EXPECT_EQ(planRender(scene(R"({"m": {"type": "lambert", "kd": 0.5}})", kTwoSpheres, kPointLight,
                             R"({"effects": ["shadows"]})"))
                .integrator,
            "whitted");
  EXPECT_EQ(planRender(scene(R"({"m": {"type": "dielectric", "eta": 1.5}})", kSphere, kPointLight))
                .integrator,
            "whitted");
  RenderPlan p =
      planRender(scene(R"({"m": {"type": "lambert", "kd": 0.5}})", kTwoSpheres, kPointLight));
  EXPECT_TRUE(p.effects.found.has(Effect::IndirectLight));
  EXPECT_EQ(p.integrator, "path");
}

TEST(RenderPlan, RoughGlassNeedsThePathTracerEvenAlone) {
  // Whitted follows delta branches only; what rough glass transmits is a glossy lobe.
  RenderPlan p = planRender(
      scene(R"({"m": {"type": "dielectric", "eta": 1.5, "roughness": 0.2, "distribution": "ggx"}})",
            kSphere, kPointLight));
  EXPECT_TRUE(p.effects.found.has(Effect::IndirectLight)) << describeEffects(p.effects.found);
  EXPECT_EQ(p.integrator, "path");
}

// Below the models' roughness threshold a glossy lobe is its mirror limit, which Whitted
// follows. A near-mirror lobe above it is glossy: under a wide light only sampling the lobe
// (the path tracer) finds what it reflects, while under a point light the local model's
// highlight is exact.
TEST(RenderPlan, MirrorLimitLobesNeedWhittedAndNearMirrorLobesUnderWideLightsThePathTracer) {
  const char* sky = R"([{"type": "environment", "radiance": "d65"}])";
  RenderPlan limit = planRender(scene(
      R"({"m": {"type": "cook_torrance", "kd": 0, "ks": 1, "roughness": 5e-5, "fresnel": "none"}})",
      kSphere, sky));
  EXPECT_EQ(describeEffects(limit.effects.found), "reflection");
  EXPECT_EQ(limit.integrator, "whitted");
  for (const char* m : {R"({"m": {"type": "cook_torrance", "ks": 1, "roughness": 0.005}})",
                        R"({"m": {"type": "ward", "ks": 0.5, "roughness": [0.002, 0.5]}})",
                        R"({"m": {"type": "blinn_phong", "kd": 0.1, "ks": 0.5, "n": 50000}})"}) {
    RenderPlan wide = planRender(scene(m, kSphere, sky));
    EXPECT_EQ(describeEffects(wide.effects.found), "indirect") << m;
    EXPECT_EQ(wide.integrator, "path") << m;
    RenderPlan point = planRender(scene(m, kSphere, kPointLight));
    EXPECT_TRUE(point.effects.found.empty()) << m << ": " << describeEffects(point.effects.found);
    EXPECT_EQ(point.integrator, "local") << m;
  }
  // Rough enough, or no specular reflectance: the local model suffices.
  for (const char* m :
       {R"({"m": {"type": "cook_torrance", "ks": 1, "roughness": 0.02}})",
        R"({"m": {"type": "blinn_phong", "kd": 0.5, "ks": 0.5, "n": 4000}})",
        R"({"m": {"type": "cook_torrance", "kd": 0.5, "ks": 0, "roughness": 1e-6}})"})
    EXPECT_EQ(planRender(scene(m, kSphere, sky)).integrator, "local") << m;
}

TEST(RenderPlan, TheDepthSaysWhetherTheSceneOrTheDefaultSetIt) {
  const char* m = R"({"m": {"type": "lambert", "kd": 0.5}})";
  RenderPlan unset = planRender(scene(m, kTwoSpheres, kPointLight), {"path", ""});
  EXPECT_EQ(unset.depthSource, "default max_depth");
  RenderPlan set =
      planRender(scene(m, kTwoSpheres, kPointLight, R"({"max_depth": 8})"), {"path", ""});
  EXPECT_EQ(set.depthSource, "scene max_depth");
  EXPECT_EQ(set.maxDepth, unset.maxDepth);
}

TEST(RenderPlan, ASceneWithNothingThatGivesLightIsWarnedBlack) {
  const char* m = R"({"m": {"type": "lambert", "kd": 0.5}})";
  EXPECT_EQ(darknessWarning(scene(m, kSphere, "[]"), "path"),
            "the scene has no light (no light source or emitting shape that emits, no ambient "
            "term): the image is black");
  // Lights of zero power are no light.
  EXPECT_NE(darknessWarning(
                scene(m, kSphere,
                      R"([{"type": "point", "position": [0, 5, 0], "intensity": 10, "scale": 0}])"),
                "path"),
            "");
  // So are lights whose spectrum is zero at every wavelength prisme renders.
  for (const char* intensity : {R"({"blackbody": 1e-300})", R"({"gaussian": [1e300, 10]})"})
    EXPECT_NE(darknessWarning(scene(m, kSphere,
                                    std::string(R"([{"type": "point", "position": [0, 5, 0], )") +
                                        R"("intensity": )" + intensity + "}]"),
                              "path"),
              "")
        << intensity;
  EXPECT_EQ(darknessWarning(scene(m, kSphere, kPointLight), "path"), "");
  const char* glowing = R"([{"type": "sphere", "radius": 1, "material": "m",
                             "emission": {"spectrum": 1}}])";
  EXPECT_EQ(darknessWarning(scene(m, glowing, "[]"), "path"), "");
  // An ambient term lights the lecture's models only.
  SceneDescription ambient = scene(m, kSphere, "[]");
  ambient.ambient = std::make_shared<ConstantCurve>(0.2);
  EXPECT_EQ(darknessWarning(ambient, "local"), "");
  EXPECT_EQ(darknessWarning(ambient, "whitted"), "");
  EXPECT_NE(darknessWarning(ambient, "path").find("not path's"), std::string::npos);
}

TEST(RenderPlan, SpectralInputDispersionAndFluorescenceNeedASpectralRepresentation) {
  auto repr = [](const std::string& material, const std::string& lights) {
    return planRender(scene(R"({"m": )" + material + "}", kSphere, lights)).representation;
  };
  EXPECT_EQ(repr(R"({"type": "lambert", "kd": "tcs01"})", kPointLight), "full:5");
  EXPECT_EQ(repr(R"({"type": "dielectric", "eta": "bk7"})", kPointLight), "full:5");
  // A grey surface under a coloured light: rgb carries the light's colour exactly.
  EXPECT_EQ(repr(R"({"type": "lambert", "kd": 0.5})",
                 R"([{"type": "point", "position": [0, 5, 0], "intensity": "a"}])"),
            "rgb");
  // The brightener under D65 fluoresces and needs the UV range; under a light that emits
  // only above its excitation band it does not fluoresce.
  RenderPlan lit =
      planRender(scene(R"({"m": {"type": "fluorescent", "preset": "optical_brightener"}})", kSphere,
                       R"([{"type": "point", "position": [0, 5, 0], "intensity": "d65"}])"));
  EXPECT_TRUE(lit.effects.found.has(Effect::Fluorescence));
  EXPECT_TRUE(lit.effects.found.has(Effect::UvRange));
  EXPECT_EQ(lit.integrator, "path");
  EXPECT_EQ(lit.lambdaMin, 300.0);
  // The local and Whitted integrators render it by its diagonal, for which UV light is
  // invisible: they pay for no bins below 360 nm.
  for (const char* integrator : {"local", "whitted"}) {
    RenderPlan diagonal = planRender(
        scene(R"({"m": {"type": "fluorescent", "preset": "optical_brightener"}})", kSphere,
              R"([{"type": "point", "position": [0, 5, 0], "intensity": "d65"}])"),
        {integrator, "full:5"});
    EXPECT_EQ(diagonal.lambdaMin, 360.0) << integrator;
  }
  RenderPlan red = planRender(
      scene(R"({"m": {"type": "fluorescent", "preset": "optical_brightener"}})", kSphere,
            R"([{"type": "point", "position": [0, 5, 0], "intensity": {"gaussian": [650, 20]}}])"));
  EXPECT_FALSE(red.effects.found.has(Effect::Fluorescence)) << planReport(red);
}

// A fluorescent hit costs hero an excitation sample per channel and full:STEP the matrix's
// band (growing with the square of the bins): the estimate counts it where fluorescence is
// simulated, and not for rgb, which drops it. Measured: full:1 costs 7-20x an rgb sample on
// the shipped fluorescent scenes, where the estimate once said 4.7x.
// Whitted follows both branches at every glass hit, which a per-sample factor cannot
// price: the plan says its estimate leaves that out, for Whitted on a scene with glass only.
TEST(RenderPlan, WhittedsEstimateSaysItLeavesOutGlassBranching) {
  const SceneDescription glass =
      scene(R"({"m": {"type": "dielectric", "eta": 1.5}})", kSphere, kPointLight);
  RenderPlan whitted = planRender(glass, {"whitted", ""});
  EXPECT_TRUE(whitted.costOmitsGlassBranches);
  EXPECT_NE(planReport(whitted).find("not counting whitted's glass branches"), std::string::npos)
      << planReport(whitted);
  EXPECT_NE(planSummary(whitted).find("more through glass"), std::string::npos);
  EXPECT_FALSE(planRender(glass, {"path", ""}).costOmitsGlassBranches);
  EXPECT_FALSE(planRender(scene(R"({"m": {"type": "lambert", "kd": 0.5}})", kSphere, kPointLight),
                          {"whitted", ""})
                   .costOmitsGlassBranches);
}

TEST(RenderPlan, TheCostEstimateCountsFluorescenceWhereItIsSimulated) {
  const std::string d65 = R"([{"type": "point", "position": [0, 5, 0], "intensity": "d65"}])";
  const SceneDescription fluorescent =
      scene(R"({"m": {"type": "fluorescent", "preset": "optical_brightener"}})", kSphere, d65);
  const SceneDescription grey = scene(R"({"m": {"type": "lambert", "kd": "tcs01"}})", kSphere, d65);
  for (const char* r : {"hero:4", "full:5", "full:1"}) {
    const RenderPlan f = planRender(fluorescent, {"path", r}), g = planRender(grey, {"path", r});
    EXPECT_GT(f.relativeCost, 1.1 * g.relativeCost) << r << ": " << planSummary(f);
  }
  EXPECT_GT(planRender(fluorescent, {"path", "full:1"}).relativeCost, 8.0);
  EXPECT_EQ(planRender(fluorescent, {"path", "rgb"}).relativeCost,
            planRender(grey, {"path", "rgb"}).relativeCost);
}

TEST(RenderPlan, NamedChoicesAreKeptAndWhatTheyCannotSimulateIsDropped) {
  SceneDescription s =
      scene(R"({"m": {"type": "lambert", "kd": "tcs01"}})", kTwoSpheres, kPointLight);
  RenderPlan p = planRender(s, {"local", "rgb"});
  EXPECT_EQ(p.integrator, "local");
  EXPECT_EQ(p.representation, "rgb");
  EXPECT_EQ(p.integratorSource, "command line");
  EXPECT_TRUE(p.dropped.has(Effect::Shadows));
  EXPECT_TRUE(p.dropped.has(Effect::IndirectLight));
  EXPECT_TRUE(p.dropped.has(Effect::Spectral));
  EXPECT_NE(p.droppedWhy.find("spectral (rgb: colour from three channels)"), std::string::npos)
      << p.droppedWhy;
  EXPECT_LT(p.relativeCost, p.cheapestCost);
  EXPECT_NE(planSummary(p).find("drops"), std::string::npos);
  RenderPlan meyer = planRender(s, {"local", "meyer"});
  EXPECT_NE(meyer.droppedWhy.find("spectral (meyer: colour from four fixed wavelengths)"),
            std::string::npos)
      << meyer.droppedWhy;
}

TEST(RenderPlan, AnUnknownEffectIsALocatedErrorWithASuggestion) {
  try {
    (void)scene(R"({"m": {"type": "lambert", "kd": 0.5}})", kSphere, kPointLight,
                R"({"effects": ["shadow"]})");
    FAIL() << "accepted an unknown effect";
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("unknown effect 'shadow'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'shadows'?"), std::string::npos) << m;
    EXPECT_NE(m.find("<plan>:1:"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace prisme
