#include "scene/scene_loader.h"

#include <memory>

#include "scene/camera_value.h"
#include "scene/json_reader.h"
#include "scene/light_value.h"
#include "scene/material_value.h"
#include "scene/shape_value.h"
#include "scene/spectrum_value.h"

namespace prisme {
namespace {

// Fraction of the 300-830 nm power below 360 nm above which an emitter counts as emitting
// UV. Any real amount counts: daylight's 4% (D65) excites optical brighteners as surely as
// a black light's 365 nm line does. Whether the range is extended is decided with the
// materials (SceneDescription::needsUvRange).
constexpr double kUvPowerFraction = 1e-6;

SceneDescription build(const json::Document& doc) {
  const json::Value& root = doc.root();
  json::ObjectReader r(root, "the scene");
  // Unknown keys are checked before missing ones: "camrea" should be reported as a typo,
  // not as a missing camera.
  const json::Value* camera = r.optional("camera");
  const json::Value* render = r.optional("render");
  const json::Value* materials = r.optional("materials");
  const json::Value* shapes = r.optional("shapes");
  const json::Value* lights = r.optional("lights");
  const json::Value* ambient = r.optional("ambient");
  r.finish();
  if (!camera) r.required("camera");

  SceneDescription scene;
  scene.file = doc.fileName();
  scene.camera = parseCamera(*camera);
  if (render) scene.render = parseRender(*render);
  // Ia is a light: an RGB triplet means what it means for emitters.
  if (ambient) scene.ambient = parseSpectrum(*ambient, SpectrumRole::Emission);
  // Materials before shapes: shapes name them.
  if (materials) scene.materials = parseMaterials(*materials);
  if (shapes) {
    MaterialLookup lookup = materialLookup(scene.materials);
    for (size_t i = 0; i < shapes->items().size(); ++i)
      appendShapes((*shapes)[i], i, scene, lookup);
  }
  if (lights) {
    const json::Value* environment = nullptr;
    for (size_t i = 0; i < lights->items().size(); ++i) {
      scene.lights.push_back(parseLight((*lights)[i], i));
      // The renderer has one environment (pbrt-v4 and Mitsuba allow one too); a second would
      // silently replace the first. Two constant environments are one with the summed radiance.
      if (scene.lights.back().kind != LightDescription::Kind::Environment) continue;
      if (environment)
        throw(*lights)[i].error(
            "a second environment light; a scene has at most one (the first is at line " +
            std::to_string(environment->line()) +
            "): give one environment whose radiance is the sum");
      environment = &(*lights)[i];
    }
  }

  for (const ShapeDescription& s : scene.shapes)
    if (s.emission && hasUvPower(*s.emission->radiance)) scene.hasUvLight = true;
  for (const LightDescription& l : scene.lights)
    if (hasUvPower(*l.spectrum)) scene.hasUvLight = true;
  for (const MaterialDescription& m : scene.materials)
    if (m.reradiation && !m.diagonalOnly && m.reradiation->excitedBelow(kLambdaMin))
      scene.hasUvResponse = true;
  return scene;
}

}  // namespace

bool hasUvPower(const SpectralCurve& emission) {
  const ConstantCurve one(1.0);
  double total = integrateProduct(emission, one, kLambdaMinUv, kLambdaMax);
  double uv = integrateProduct(emission, one, kLambdaMinUv, kLambdaMin);
  return total > 0.0 && uv > kUvPowerFraction * total;
}

SceneDescription loadScene(const std::string& path) {
  std::unique_ptr<json::Document> doc = json::Document::load(path);
  return build(*doc);
}

SceneDescription parseScene(std::string text, const std::string& fileName) {
  std::unique_ptr<json::Document> doc = json::Document::parse(std::move(text), fileName);
  return build(*doc);
}

}  // namespace prisme
