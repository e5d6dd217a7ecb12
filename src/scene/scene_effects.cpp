#include "scene/scene_effects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "core/format.h"
#include "scene/scene_description.h"
#include "spectral/spectrum_library.h"

namespace prisme {

namespace {

constexpr const char* kNames[] = {"shadows",    "reflection",   "refraction", "indirect",
                                  "dispersion", "fluorescence", "spectral",   "uv"};

int indexOf(Effect e) {
  int i = 0;
  for (unsigned b = static_cast<unsigned>(e); b > 1; b >>= 1) ++i;
  return i;
}

// The materials shapes actually use, mixes resolved to their leaves.
std::vector<const MaterialDescription*> usedLeaves(const SceneDescription& s) {
  const std::vector<char> used = materialsInUse(s);
  std::vector<const MaterialDescription*> out;
  for (size_t i = 0; i < used.size(); ++i)
    if (used[i] && s.materials[i].type != MaterialType::Mix) out.push_back(&s.materials[i]);
  return out;
}

// Flat over the visible range: a grey reflectance, an equal-energy light.
bool isFlat(const SpectralCurve& c) {
  double lo = c.eval(kLambdaMin), hi = lo;
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 5.0) {
    lo = std::min(lo, c.eval(nm));
    hi = std::max(hi, c.eval(nm));
  }
  return hi - lo <= 1e-6 * std::max(std::abs(hi), 1e-30);
}

// Proportional to D65 within 1% over 400-700 nm, where the observer weighs most.
bool isD65Like(const SpectralCurve& c) {
  CurvePtr d65 = namedSpectrum("d65");
  double k = c.eval(560.0) / d65->eval(560.0);
  if (!(k > 0.0)) return false;
  for (double nm = 400.0; nm <= 700.0; nm += 10.0)
    if (std::abs(c.eval(nm) - k * d65->eval(nm)) > 0.01 * k * d65->eval(nm)) return false;
  return true;
}

// Reflectances, indices and emission curves given as numbers or RGB: what rgb carries as is.
bool isRgbInput(const CurvePtr& c) {
  return !c || c->sourceRgb().has_value() || isFlat(*c);
}

std::vector<const SpectralCurve*> lightCurves(const SceneDescription& s) {
  std::vector<const SpectralCurve*> out;
  for (const ShapeDescription& shape : s.shapes)
    if (shape.emission && shape.emission->radiance) out.push_back(shape.emission->radiance.get());
  for (const LightDescription& l : s.lights)
    if (l.spectrum) out.push_back(l.spectrum.get());
  return out;
}

// A specular reflectance that reflects something: a texture, or a curve above 0 somewhere.
bool reflectsSpecularly(const MaterialDescription& m) {
  if (m.ksTexture) return true;
  if (!m.ks) return false;
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 5.0)
    if (m.ks->eval(nm) > 0.0) return true;
  return false;
}

// A glossy lobe below the models' roughness threshold (materials/models/common.h, 1e-4 on
// both axes) is replaced by its mirror limit: the material reflects specularly.
bool deltaLimitLobe(const MaterialDescription& m) {
  const bool halfVector = m.type == MaterialType::CookTorrance || m.type == MaterialType::Ward;
  return halfVector && reflectsSpecularly(m) && !m.alphaXTexture && !m.alphaYTexture &&
         std::max(m.alphaX, m.alphaY) < 1e-4f;
}

// A glossy lobe narrower than about half a degree on some axis: a microfacet roughness below
// 0.01, or a Phong exponent above 2 / 0.01^2 - 2 (the Beckmann roughness sqrt(2 / (n + 2))
// that matches a Phong lobe, Walter et al. 2007). A textured parameter counts by the value
// the description holds for it, the texture's largest.
bool nearMirrorLobe(const MaterialDescription& m) {
  constexpr float kAlpha = 0.01f, kExponent = 2.0f / (kAlpha * kAlpha) - 2.0f;
  if (!reflectsSpecularly(m) || deltaLimitLobe(m)) return false;
  switch (m.type) {
    case MaterialType::CookTorrance:
    case MaterialType::Ward:
      return std::min(m.alphaX, m.alphaY) < kAlpha;
    case MaterialType::Phong:
    case MaterialType::PhongClassic:
    case MaterialType::BlinnPhong:
      return m.exponent > kExponent;
    default:
      return false;
  }
}

// Whether some light emits where the material absorbs to reradiate: the reradiated power
// (each excitation wavelength's light times its off-diagonal column sum), every 5 nm, against
// the light's own power. An analytic tail that is 1e-188 of the peak is not light.
bool litInExcitationBand(const BispectralFunction& m,
                         const std::vector<const SpectralCurve*>& lights) {
  constexpr double kStep = 5.0, kFraction = 1e-6;
  for (const SpectralCurve* e : lights) {
    double total = 0.0, reradiated = 0.0;
    for (double i = kLambdaMinUv; i <= kLambdaMax; i += kStep) {
      const double power = std::max(0.0, e->eval(i));
      total += power;
      if (!(power > 0.0)) continue;
      double column = 0.0;
      for (double o = i + kStep; o <= kLambdaMax; o += kStep) column += m.eval(o, i) * kStep;
      reradiated += power * column;
    }
    if (total > 0.0 && reradiated > kFraction * total) return true;
  }
  return false;
}

bool isPlanar(const TriangleMesh& mesh) {
  if (mesh.positions.size() < 4) return true;
  // The normal of the first non-degenerate triangle, and every vertex against its plane.
  Vec3d n(0.0), p0(mesh.positions[0]);
  for (const glm::uvec3& t : mesh.indices) {
    Vec3d c = faceCross(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]);
    if (glm::length(c) > 0.0) {
      n = glm::normalize(c);
      p0 = Vec3d(mesh.positions[t.x]);
      break;
    }
  }
  double extent = 0.0;
  for (const Vec3& p : mesh.positions) extent = std::max(extent, glm::length(Vec3d(p) - p0));
  for (const Vec3& p : mesh.positions)
    if (std::abs(glm::dot(Vec3d(p) - p0, n)) > 1e-5 * extent) return false;
  return true;
}

// Whether a mesh bounds a convex solid that every viewpoint of the scene (the camera, the
// point-like lights) is outside of: then no point of it can hide or light another point of
// it, like an analytic sphere seen from outside. Closed: every edge of a non-degenerate
// triangle shared by exactly two of them, matched by position (a UV sphere's seam repeats its
// vertices); convex: every vertex on or behind every face plane, the faces turned away from
// the centroid. Meshes above kMaxTriangles count as not convex (the test is quadratic; the
// answer only lets the plan leave effects out).
bool isClosedConvexSeenFromOutside(const TriangleMesh& mesh, const SceneDescription& s) {
  constexpr size_t kMaxTriangles = 20000;
  if (mesh.indices.size() < 4 || mesh.indices.size() > kMaxTriangles) return false;
  Vec3d centroid(0.0);
  std::vector<std::pair<Vec3d, Vec3d>> planes;  // (point, unit normal)
  double extent = 0.0;
  for (const Vec3& p : mesh.positions) centroid += Vec3d(p);
  centroid /= double(mesh.positions.size());
  for (const Vec3& p : mesh.positions) extent = std::max(extent, glm::length(Vec3d(p) - centroid));
  if (!(extent > 0.0)) return false;
  // Vertices match on a grid of 1e-6 of the size: a seam's repeated vertices come from
  // cos(0) and cos(2 pi), equal only to rounding.
  using Key = std::array<long long, 3>;
  const auto key = [&](const Vec3& p) {
    const Vec3d q = (Vec3d(p) - centroid) / (1e-6 * extent);
    return Key{std::llround(q.x), std::llround(q.y), std::llround(q.z)};
  };
  std::map<std::pair<Key, Key>, int> edges;
  for (const glm::uvec3& t : mesh.indices) {
    const Vec3 &a = mesh.positions[t.x], &b = mesh.positions[t.y], &c = mesh.positions[t.z];
    const Vec3d n = glm::cross(Vec3d(b) - Vec3d(a), Vec3d(c) - Vec3d(a));
    const double area2 = glm::length(n);
    if (!(area2 > 1e-12 * extent * extent)) continue;
    const Vec3d unit = n / area2;
    planes.push_back({Vec3d(a), glm::dot(unit, Vec3d(a) - centroid) < 0.0 ? -unit : unit});
    for (auto [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      const Key ku = key(u), kv = key(v);
      if (ku == kv) continue;  // shorter than the grid
      ++edges[ku < kv ? std::pair{ku, kv} : std::pair{kv, ku}];
    }
  }
  if (planes.size() < 4) return false;
  for (const auto& [edge, count] : edges)
    if (count != 2) return false;
  const double tolerance = 1e-5 * extent;
  for (const auto& [p0, n] : planes)
    for (const Vec3& p : mesh.positions)
      if (glm::dot(Vec3d(p) - p0, n) > tolerance) return false;
  // Outside: in front of some face plane.
  const auto outside = [&](const Vec3& q) {
    for (const auto& [p0, n] : planes)
      if (glm::dot(Vec3d(q) - p0, n) > tolerance) return true;
    return false;
  };
  if (!outside(s.camera.position)) return false;
  for (const LightDescription& l : s.lights)
    if ((l.kind == LightDescription::Kind::Point || l.kind == LightDescription::Kind::Spot) &&
        !outside(l.position))
      return false;
  return true;
}

// An analytic sphere with the camera or a point-like light inside it (or on it) is a closed
// room seen from within: it shades and lights itself, unlike a sphere seen from outside.
bool sphereSeenFromInside(const ShapeDescription& sphere, const SceneDescription& s) {
  const auto inside = [&](const Vec3& q) {
    return glm::length(Vec3d(q) - Vec3d(sphere.center)) <= double(sphere.radius) * (1.0 + 1e-6);
  };
  if (inside(s.camera.position)) return true;
  for (const LightDescription& l : s.lights)
    if ((l.kind == LightDescription::Kind::Point || l.kind == LightDescription::Kind::Spot) &&
        inside(l.position))
      return true;
  return false;
}

// Every shape a planar mesh in one common plane: such surfaces cannot see each other, so
// they neither shade nor light one another (a strip of flat steps, a split quad).
bool allInOnePlane(const SceneDescription& s) {
  if (s.shapes.empty()) return false;
  Vec3d n(0.0), p0(0.0);
  double extent = 0.0;
  for (const ShapeDescription& shape : s.shapes) {
    if (shape.kind != ShapeDescription::Kind::Mesh || !isPlanar(shape.mesh)) return false;
    for (const Vec3& p : shape.mesh.positions) extent = std::max(extent, double(glm::length(p)));
  }
  for (const ShapeDescription& shape : s.shapes)
    for (const glm::uvec3& t : shape.mesh.indices) {
      Vec3d c = faceCross(shape.mesh.positions[t.x], shape.mesh.positions[t.y],
                          shape.mesh.positions[t.z]);
      if (glm::length(c) > 0.0) {
        n = glm::normalize(c);
        p0 = Vec3d(shape.mesh.positions[t.x]);
        break;
      }
    }
  if (n == Vec3d(0.0)) return false;
  for (const ShapeDescription& shape : s.shapes)
    for (const Vec3& p : shape.mesh.positions)
      if (std::abs(glm::dot(Vec3d(p) - p0, n)) > 1e-5 * std::max(extent, 1e-30)) return false;
  return true;
}

}  // namespace

// Iteratively: the loader has checked the mix graph for cycles, the visited marks bound the
// walk anyway.
std::vector<char> materialsInUse(const SceneDescription& s) {
  std::vector<char> used(s.materials.size(), 0);
  std::vector<int> stack;
  for (const ShapeDescription& shape : s.shapes)
    if (shape.material >= 0) stack.push_back(shape.material);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    if (i < 0 || static_cast<size_t>(i) >= used.size() || used[i]) continue;
    used[i] = 1;
    if (s.materials[i].type == MaterialType::Mix) {
      stack.push_back(s.materials[i].mixA);
      stack.push_back(s.materials[i].mixB);
    }
  }
  return used;
}

std::string_view effectName(Effect e) {
  return kNames[indexOf(e)];
}

std::optional<Effect> parseEffect(std::string_view name) {
  for (Effect e : kAllEffects)
    if (effectName(e) == name) return e;
  return std::nullopt;
}

std::vector<std::string> effectNames() {
  return std::vector<std::string>(std::begin(kNames), std::end(kNames));
}

std::string describeEffects(EffectSet s) {
  std::string out;
  for (Effect e : kAllEffects)
    if (s.has(e)) out += (out.empty() ? "" : ", ") + std::string(effectName(e));
  return out.empty() ? "none" : out;
}

SceneEffects analyseEffects(const SceneDescription& s) {
  SceneEffects result;
  result.findings.resize(std::size(kAllEffects));
  for (size_t i = 0; i < std::size(kAllEffects); ++i) result.findings[i].effect = kAllEffects[i];
  auto set = [&](Effect e, bool present, std::string why) {
    EffectFinding& f = result.findings[indexOf(e)];
    f.present = present;
    f.why = std::move(why);
    if (present) result.found.add(e);
  };

  const std::vector<const MaterialDescription*> leaves = usedLeaves(s);
  const std::vector<const SpectralCurve*> lights = lightCurves(s);
  size_t receivers = 0, meshes = 0, curved = 0, insideSpheres = 0;
  for (const ShapeDescription& shape : s.shapes) {
    if (shape.material >= 0) ++receivers;
    if (shape.kind == ShapeDescription::Kind::Mesh) {
      ++meshes;
      if (!isPlanar(shape.mesh) && !isClosedConvexSeenFromOutside(shape.mesh, s)) ++curved;
    } else if (sphereSeenFromInside(shape, s)) {
      ++insideSpheres;
    }
  }
  const bool anyLight = !lights.empty();
  const bool coplanar = s.shapes.size() >= 2 && allInOnePlane(s);

  // Shadows: a second shape to stand in the light's way, or a mesh that can shade itself.
  if (!anyLight)
    set(Effect::Shadows, false, "no light");
  else if (coplanar)
    set(Effect::Shadows, false, "every shape lies in one plane: none can shade another");
  else if (s.shapes.size() >= 2)
    set(Effect::Shadows, true, std::to_string(s.shapes.size()) + " shapes: one can shade another");
  else if (curved > 0)
    set(Effect::Shadows, true, "a non-planar mesh can shade itself");
  else if (insideSpheres > 0)
    set(Effect::Shadows, true, "a sphere seen from inside can shade itself");
  else
    set(Effect::Shadows, false, "a single convex shape cannot shade itself");

  auto firstOf = [&](auto predicate) -> const MaterialDescription* {
    for (const MaterialDescription* m : leaves)
      if (predicate(*m)) return m;
    return nullptr;
  };
  const MaterialDescription* specular = firstOf([](const MaterialDescription& m) {
    return m.type == MaterialType::Mirror || m.type == MaterialType::Conductor ||
           m.type == MaterialType::Dielectric || deltaLimitLobe(m);
  });
  set(Effect::Reflection, specular != nullptr,
      !specular                   ? "no mirror, conductor or glass"
      : deltaLimitLobe(*specular) ? "material '" + specular->name +
                                        "' is smoother than roughness 1e-4: its lobe is a mirror"
                                  : "material '" + specular->name + "' reflects specularly");
  const MaterialDescription* glass =
      firstOf([](const MaterialDescription& m) { return m.type == MaterialType::Dielectric; });
  set(Effect::Refraction, glass != nullptr,
      glass ? "material '" + glass->name + "' is a dielectric" : "no dielectric");

  // Interreflection: two reflecting shapes, or one that can see itself. Rough glass spreads
  // what it transmits into a glossy lobe, which Whitted's delta branches cannot follow.
  const MaterialDescription* roughGlass = firstOf([](const MaterialDescription& m) {
    return m.type == MaterialType::Dielectric && m.rough && (m.alphaX > 0.0f || m.alphaY > 0.0f);
  });
  // A near-mirror glossy lobe under an area or environment light: light sampling alone almost
  // never finds the directions it reflects (the local and Whitted integrators leave it black
  // or speckled); sampling the lobe, as the path tracer does, finds them.
  const bool wideLight =
      std::any_of(
          s.shapes.begin(), s.shapes.end(),
          [](const ShapeDescription& sh) { return sh.emission && sh.emission->radiance; }) ||
      std::any_of(s.lights.begin(), s.lights.end(), [](const LightDescription& l) {
        return l.kind == LightDescription::Kind::Environment;
      });
  const MaterialDescription* nearMirror =
      wideLight ? firstOf([](const MaterialDescription& m) { return nearMirrorLobe(m); }) : nullptr;
  if (roughGlass)
    set(Effect::IndirectLight, true,
        "material '" + roughGlass->name + "' is a rough dielectric: it scatters what it transmits");
  else if (nearMirror)
    set(Effect::IndirectLight, true,
        "material '" + nearMirror->name +
            "' has a near-mirror lobe: what it reflects of a wide light is found by sampling it");
  else if (coplanar)
    set(Effect::IndirectLight, false, "every shape lies in one plane: none sees another");
  else if (receivers >= 2)
    set(Effect::IndirectLight, true,
        std::to_string(receivers) + " shapes with materials reflect light onto each other");
  else if (receivers == 1 && curved > 0)
    set(Effect::IndirectLight, true, "a non-planar mesh can reflect light onto itself");
  else if (receivers == 1 && insideSpheres > 0)
    set(Effect::IndirectLight, true, "a sphere seen from inside reflects light onto itself");
  else
    set(Effect::IndirectLight, false,
        receivers == 0 ? "nothing reflects" : "a single convex shape sees no other surface");

  const MaterialDescription* dispersive = firstOf([](const MaterialDescription& m) {
    return m.type == MaterialType::Dielectric && m.dispersive;
  });
  set(Effect::Dispersion, dispersive != nullptr,
      dispersive ? "the index of '" + dispersive->name + "' varies with wavelength"
                 : (glass ? "every index of refraction is constant" : "no dielectric"));

  const MaterialDescription* fluorescent = firstOf([](const MaterialDescription& m) {
    return m.type == MaterialType::Fluorescent && m.reradiation && !m.diagonalOnly;
  });
  const MaterialDescription* lit = firstOf([&](const MaterialDescription& m) {
    return m.type == MaterialType::Fluorescent && m.reradiation && !m.diagonalOnly &&
           litInExcitationBand(*m.reradiation, lights);
  });
  set(Effect::Fluorescence, lit != nullptr,
      lit ? "'" + lit->name + "' is lit in its excitation band"
          : (fluorescent ? "no light reaches the excitation band of '" + fluorescent->name + "'"
                         : "no fluorescent material"));

  // Spectral colour: a reflectance or index given as a spectrum, or a light whose colour is
  // not D65's on coloured surfaces (rgb projects reflectances under D65).
  const MaterialDescription* spectralMaterial = firstOf([](const MaterialDescription& m) {
    for (const CurvePtr* c : {&m.kd, &m.ks, &m.reflectance, &m.eta, &m.k})
      if (!isRgbInput(*c)) return true;
    return m.type == MaterialType::Fluorescent && !m.diagonalOnly;
  });
  const MaterialDescription* coloured = firstOf([](const MaterialDescription& m) {
    for (const CurvePtr* c : {&m.kd, &m.ks, &m.reflectance})
      if (*c && !isFlat(**c)) return true;
    return false;
  });
  const SpectralCurve* oddLight = nullptr;
  for (const SpectralCurve* c : lights)
    if (!c->sourceRgb() && !isD65Like(*c) && !isFlat(*c)) oddLight = c;
  if (spectralMaterial)
    set(Effect::Spectral, true, "material '" + spectralMaterial->name + "' is given as a spectrum");
  else if (oddLight && coloured)
    set(Effect::Spectral, true,
        "a light that is not D65-like white falls on coloured material '" + coloured->name + "'");
  else
    set(Effect::Spectral, false,
        oddLight ? "lights are not D65-like, but every surface is grey"
                 : "RGB or grey inputs under D65-like or RGB lights");

  set(Effect::UvRange, s.needsUvRange(),
      s.needsUvRange() ? "a light emits below 360 nm and a fluorescent material responds there"
      : s.hasUvLight   ? "a light emits below 360 nm, but nothing turns it into visible light"
                       : "no light emits below 360 nm");

  result.needed = result.found;
  if (s.render.effects) {
    result.listed = true;
    result.needed = EffectSet{*s.render.effects};
    // The range follows the content: it is a consequence of fluorescence, not a choice.
    if (result.found.has(Effect::UvRange) && result.needed.has(Effect::Fluorescence))
      result.needed.add(Effect::UvRange);
  }
  return result;
}

}  // namespace prisme
