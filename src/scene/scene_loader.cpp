#include "scene/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/format.h"
#include "scene/camera_value.h"
#include "scene/json_reader.h"
#include "scene/light_value.h"
#include "scene/material_value.h"
#include "scene/scene_effects.h"
#include "scene/shape_value.h"
#include "scene/spectrum_value.h"
#include "spectral/reradiation_matrix.h"

namespace prisme {
namespace {

// Above 1 by more than measurement noise.
constexpr double kQuantumYieldWarning = 1.05;

// Fraction of the 300-830 nm power below 360 nm above which an emitter counts as emitting
// UV. Any real amount counts: daylight's 4% (D65) excites optical brighteners as surely as
// a black light's 365 nm line does. Whether the range is extended is decided with the
// materials (SceneDescription::needsUvRange).
constexpr double kUvPowerFraction = 1e-6;

// A material no shape uses, directly or as a part of a mix a shape uses, is most likely a
// typo in a shape's "material" or a leftover: said at its key, as a compiler notes an unused
// variable. (A name a shape gives that no material has is an error already.)
void warnUnusedMaterials(const json::Value& materials, const std::string& file,
                         SceneDescription& scene) {
  const std::vector<char> used = materialsInUse(scene);
  const MaterialLookup byName = materialLookup(scene.materials);
  if (materials.type() != json::Type::Object) return;
  for (const json::Member& m : materials.members())
    if (auto it = byName.find(m.key); it != byName.end() && !used[it->second])
      scene.warnings.push_back(locationPrefix({file, m.keyLine, m.keyColumn}) + "material '" +
                               m.key + "' is defined but no shape uses it");
}

// A measured matrix whose column reradiates more photons than it absorbs (a quantum yield
// above 1) is accepted when its energy stays within the limit, since where a band absorbs
// almost nothing the yield is a ratio of two small, noisy numbers; but it is said, at the
// material, with the band.
void warnQuantumYieldsAboveOne(const json::Value& materials, const std::string& file,
                               SceneDescription& scene) {
  if (materials.type() != json::Type::Object) return;
  const MaterialLookup byName = materialLookup(scene.materials);
  for (const json::Member& m : materials.members()) {
    auto it = byName.find(m.key);
    if (it == byName.end()) continue;
    const auto* matrix =
        dynamic_cast<const ReradiationMatrix*>(scene.materials[it->second].reradiation.get());
    if (!matrix) continue;
    size_t worst = 0;
    for (size_t i = 0; i < matrix->excitation().size(); ++i)
      if (matrix->quantumYield(i) > matrix->quantumYield(worst)) worst = i;
    if (!matrix->excitation().empty() && matrix->quantumYield(worst) > kQuantumYieldWarning)
      scene.warnings.push_back(
          locationPrefix({file, m.keyLine, m.keyColumn}) + "material '" + m.key +
          "': its reradiation matrix '" + matrix->name() + "' has a quantum yield of " +
          formatNumber(matrix->quantumYield(worst)) + " at " +
          formatNumber(matrix->excitation()[worst]) +
          " nm excitation: more photons out than absorbed, which no fluorescent material "
          "does (check the file; it renders as given)");
  }
}

// Offsets and tests scale with the geometry (geometry/ray_offset.h), so a scene renders the
// same at any size down to ~1e-8 units (scenes/hard/enclosure.json scaled: L = 1 to 0.1%
// at 1e-9, 25% lost at 1e-10). Below, areas and squared distances leave single precision's
// normal range and light is lost: said, at the shapes.
constexpr double kSmallestExtent = 1e-8;
void warnTinyScene(const json::Value& shapes, SceneDescription& scene) {
  Vec3d lo(HUGE_VAL), hi(-HUGE_VAL);
  for (const ShapeDescription& shape : scene.shapes) {
    if (shape.kind == ShapeDescription::Kind::Sphere) {
      lo = glm::min(lo, Vec3d(shape.center) - double(shape.radius));
      hi = glm::max(hi, Vec3d(shape.center) + double(shape.radius));
    }
    for (const Vec3& p : shape.mesh.positions) {
      lo = glm::min(lo, Vec3d(p));
      hi = glm::max(hi, Vec3d(p));
    }
  }
  const double extent = glm::length(hi - lo);
  if (!(extent > 0.0 && extent < kSmallestExtent)) return;
  scene.warnings.push_back(locationPrefix(shapes.location()) + "the scene's shapes span " +
                           formatNumber(extent) +
                           " units: below 1e-8 units, areas and squared distances leave single "
                           "precision's range and light is lost (model the scene in larger "
                           "units)");
}

// Whether material i, or a part of it if it is a mix, reads a texture (at uv).
bool readsTexture(const SceneDescription& scene, int i, int depth = 0) {
  if (i < 0 || static_cast<size_t>(i) >= scene.materials.size() || depth > 64) return false;
  const MaterialDescription& m = scene.materials[i];
  if (m.type == MaterialType::Mix)
    return m.mixWeightTexture || readsTexture(scene, m.mixA, depth + 1) ||
           readsTexture(scene, m.mixB, depth + 1);
  return m.kdTexture || m.ksTexture || m.reflectanceTexture || m.kaTexture || m.etaTexture ||
         m.kTexture || m.alphaXTexture || m.alphaYTexture || m.exponentTexture;
}

// A textured material on a mesh without uvs reads its texture at the triangles' barycentric
// coordinates, a pattern repeated on every triangle: rarely what the scene means (an OBJ
// whose faces have no vt, a glTF without TEXCOORD_0). Said at the shape, once per material.
void warnTexturesWithoutUvs(const json::Value& value, size_t firstShape, SceneDescription& scene) {
  std::vector<int> warned;
  for (size_t k = firstShape; k < scene.shapes.size(); ++k) {
    const ShapeDescription& shape = scene.shapes[k];
    if (shape.kind != ShapeDescription::Kind::Mesh || !shape.mesh.uvs.empty()) continue;
    if (!readsTexture(scene, shape.material)) continue;
    if (std::find(warned.begin(), warned.end(), shape.material) != warned.end()) continue;
    warned.push_back(shape.material);
    scene.warnings.push_back(locationPrefix(value.location()) + "material '" +
                             scene.materials[shape.material].name +
                             "' reads a texture, but this mesh has no uvs: every triangle "
                             "repeats the texture over its barycentric coordinates");
  }
}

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
    for (size_t i = 0; i < shapes->items().size(); ++i) {
      const size_t before = scene.shapes.size();
      appendShapes((*shapes)[i], i, scene, lookup);
      warnTexturesWithoutUvs((*shapes)[i], before, scene);
    }
    warnTinyScene(*shapes, scene);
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

  if (materials) {
    warnUnusedMaterials(*materials, doc.fileName(), scene);
    warnQuantumYieldsAboveOne(*materials, doc.fileName(), scene);
  }

  for (const ShapeDescription& s : scene.shapes)
    if (s.emission && hasUvPower(*s.emission->radiance)) scene.hasUvLight = true;
  for (const LightDescription& l : scene.lights)
    if (hasUvPower(*l.spectrum)) scene.hasUvLight = true;
  // Only materials a shape uses: an unused fluorescent definition must not widen the
  // wavelength range the render pays for.
  const std::vector<char> used = materialsInUse(scene);
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const MaterialDescription& m = scene.materials[i];
    if (used[i] && m.reradiation && !m.diagonalOnly && m.reradiation->excitedBelow(kLambdaMin))
      scene.hasUvResponse = true;
  }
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
