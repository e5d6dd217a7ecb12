#include "integrators/render_plan.h"

#include <cmath>
#include <sstream>

#include "core/format.h"
#include "integrators/integrator_registry.h"
#include "scene/scene_description.h"
#include "spectral/curve_checks.h"
#include "spectral/representation_dispatch.h"

namespace prisme {

namespace {

// What a sample costs in each representation, relative to rgb: full:5 1.66x and hero:4
// 1.22x on the Cornell box (benchmarks/render_throughput.cpp, README "Speed"), scaled by
// the number of channels a representation carries.
double representationCost(const RepresentationSpec& spec, bool uv) {
  using K = RepresentationSpec::Kind;
  switch (spec.kind) {
    case K::Rgb:
    case K::Meyer:
      return 1.0;
    case K::Hero:
      return 1.0 + 0.055 * spec.heroCount;
    case K::Full: {
      double bins = ((uv ? kLambdaMax - kLambdaMinUv : kLambdaMax - kLambdaMin) / spec.step) + 1;
      return 1.0 + 0.66 * bins / 95.0;
    }
  }
  return 1.0;
}

// What simulating fluorescence adds per sample, relative to an rgb sample: hero samples an
// excitation wavelength per channel at a fluorescent hit, full:STEP applies the reradiation
// matrix's band, whose size grows with the square of the bins. Measured on
// scenes/fluorescence/ (under_d65, under_blacklight, cornell_fluorescent) against the same
// scenes with the fluorescence made diagonal: hero:4 +0.15 to +0.38, full:5 +0.4 to +0.8,
// full:1 +4.5 to +15. It depends on how much of what the camera sees fluoresces, which the
// plan does not know: the figures are for scenes like those.
double fluorescenceCost(const RepresentationSpec& spec, bool uv) {
  using K = RepresentationSpec::Kind;
  if (spec.kind == K::Hero) return 0.075 * spec.heroCount;
  if (spec.kind != K::Full) return 0.0;
  double bins = ((uv ? kLambdaMax - kLambdaMinUv : kLambdaMax - kLambdaMin) / spec.step) + 1;
  return 0.65 * std::pow(bins / 95.0, 1.5);
}

const char* kSpectralWhy[] = {"",
                              "",
                              "",
                              "",
                              "approximated at the channels' nominal wavelengths",
                              "rendered as the diagonal reflectance",
                              "colour from three channels",
                              "no range below 360 nm"};

}  // namespace

std::string gouraudWarning(const SceneDescription& scene, const std::string& integrator) {
  if (integrator == "local") return {};
  for (const ShapeDescription& s : scene.shapes)
    if (s.kind == ShapeDescription::Kind::Mesh && s.mesh.shading == ShadingMode::Gouraud)
      return "gouraud shading is a local-model technique; " + integrator +
             " shades it per hit like phong";
  return {};
}

std::string darknessWarning(const SceneDescription& scene, const std::string& integrator) {
  // A light whose spectrum is zero at every wavelength prisme renders gives none: "scale": 0,
  // a blackbody at 1e-300 K, a Gaussian centred far outside 300-830 nm.
  const auto emits = [](const CurvePtr& c) {
    if (!c || !(c->maxValue() > 0.0)) return false;
    for (double nm : checkWavelengths(*c))
      if (c->eval(nm) > 0.0) return true;
    return false;
  };
  for (const LightDescription& l : scene.lights)
    if (emits(l.spectrum)) return {};
  for (const ShapeDescription& s : scene.shapes)
    if (s.emission && emits(s.emission->radiance)) return {};
  const bool addsAmbient = integrator == "local" || integrator == "whitted";
  if (emits(scene.ambient) && addsAmbient) return {};
  return std::string("the scene has no light (no light source or emitting shape that emits") +
         (emits(scene.ambient)
              ? "; its ambient term is the local and Whitted models' only, not " + integrator + "'s"
              : ", no ambient term") +
         "): the image is black";
}

unsigned integratorSimulates(const std::string& integrator) {
  const IntegratorInfo* info = findIntegrator(integrator);
  return info ? info->simulates : 0u;
}

unsigned representationSimulates(const std::string& representation) {
  RepresentationSpec spec = RepresentationSpec::parse(representation);
  EffectSet all = EffectSet::all();
  if (spec.kind == RepresentationSpec::Kind::Rgb || spec.kind == RepresentationSpec::Kind::Meyer)
    return all
        .minus(EffectSet::of(
            {Effect::Spectral, Effect::Fluorescence, Effect::Dispersion, Effect::UvRange}))
        .bits;
  return all.bits;
}

RenderPlan planRender(const SceneDescription& scene, const PlanOverrides& overrides) {
  RenderPlan plan;
  plan.effects = analyseEffects(scene);
  const EffectSet need = plan.effects.needed;

  // The first integrator of the registry (cheapest first) that simulates the transport.
  const EffectSet spectralOnes =
      EffectSet::of({Effect::Dispersion, Effect::Spectral, Effect::UvRange});
  const EffectSet transport = need.minus(spectralOnes);
  plan.cheapestIntegrator = std::string(kIntegrators.back().name);
  for (const IntegratorInfo& info : kIntegrators)
    if (EffectSet{info.simulates}.covers(transport)) {
      plan.cheapestIntegrator = std::string(info.name);
      break;
    }
  const bool spectral = need.has(Effect::Spectral) || need.has(Effect::Fluorescence) ||
                        need.has(Effect::Dispersion) || need.has(Effect::UvRange);
  // full:5 rather than hero:4: at equal noise it is the faster of the two on every scene
  // benchmarks/hero_equal_noise.sh measures.
  plan.cheapestRepresentation = spectral ? "full:5" : "rgb";

  if (!overrides.integrator.empty()) {
    plan.integrator = overrides.integrator;
    plan.integratorSource = "command line";
  } else if (scene.render.integratorGiven) {
    plan.integrator = scene.render.integrator;
    plan.integratorSource = "scene file";
  } else {
    plan.integrator = plan.cheapestIntegrator;
    plan.integratorSource = "the effects";
  }
  if (!overrides.representation.empty()) {
    plan.representation = RepresentationSpec::parse(overrides.representation).name();
    plan.representationSource = "command line";
  } else if (scene.render.representationGiven) {
    plan.representation = RepresentationSpec::parse(scene.render.representation).name();
    plan.representationSource = "scene file";
  } else {
    plan.representation = plan.cheapestRepresentation;
    plan.representationSource = "the effects";
  }

  // Depth: nothing beyond the first hit for the local model; for path tracing without
  // indirect light or specular chains, the first vertex's direct light (fluorescence
  // included) is all there is.
  auto depthFor = [&](const std::string& integrator) {
    if (integrator == "local") return 0;
    if (integrator == "path" && !need.has(Effect::IndirectLight) && !need.has(Effect::Reflection) &&
        !need.has(Effect::Refraction))
      return std::min(1, scene.render.maxDepth);
    return scene.render.maxDepth;
  };
  plan.cheapestDepth = depthFor(plan.cheapestIntegrator);
  plan.maxDepth = plan.integratorSource == "the effects"
                      ? depthFor(plan.integrator)
                      : (plan.integrator == "local" ? 0 : scene.render.maxDepth);
  plan.depthSource = plan.integrator == "local"               ? "the local model"
                     : plan.maxDepth != scene.render.maxDepth ? "the effects"
                     : scene.render.maxDepthGiven             ? "scene max_depth"
                                                              : "default max_depth";

  RepresentationSpec spec = RepresentationSpec::parse(plan.representation);
  const bool full = spec.kind == RepresentationSpec::Kind::Full;
  plan.lambdaMin = full && needsUvBins(scene, plan.integrator) ? kLambdaMinUv : kLambdaMin;
  plan.lambdaMax = kLambdaMax;

  const EffectSet simulated{integratorSimulates(plan.integrator) &
                            representationSimulates(plan.representation)};
  plan.dropped = need.minus(simulated);
  for (Effect e : kAllEffects) {
    if (!plan.dropped.has(e)) continue;
    const bool byRepresentation = !EffectSet{representationSimulates(plan.representation)}.has(e);
    std::string why = byRepresentation ? plan.representation + ": " : plan.integrator + ": ";
    int i = 0;
    for (unsigned b = static_cast<unsigned>(e); b > 1; b >>= 1) ++i;
    const bool meyerColour =
        byRepresentation && e == Effect::Spectral && spec.kind == RepresentationSpec::Kind::Meyer;
    why += meyerColour                 ? "colour from four fixed wavelengths"
           : byRepresentation          ? kSpectralWhy[i]
           : e == Effect::Fluorescence ? "rendered as the diagonal reflectance"
                                       : "not simulated";
    plan.droppedWhy +=
        (plan.droppedWhy.empty() ? "" : "; ") + std::string(effectName(e)) + " (" + why + ")";
  }

  // The lecture's Gouraud shading is a step of the local model; other integrators shade such
  // a mesh per hit (like phong): the shading the scene asks for is not what renders.
  if (!gouraudWarning(scene, plan.integrator).empty())
    plan.droppedWhy += (plan.droppedWhy.empty() ? "" : "; ") + std::string("gouraud shading (") +
                       plan.integrator + ": shaded per hit, like phong)";

  auto cost = [&](const std::string& integrator, const std::string& representation) {
    const IntegratorInfo* info = findIntegrator(integrator);
    RepresentationSpec s = RepresentationSpec::parse(representation);
    const bool uv = s.kind == RepresentationSpec::Kind::Full && needsUvBins(scene, integrator);
    const bool fluoresces =
        need.has(Effect::Fluorescence) &&
        EffectSet{integratorSimulates(integrator) & representationSimulates(representation)}.has(
            Effect::Fluorescence);
    return (info ? info->relativeCost : 1.0) *
           (representationCost(s, uv) + (fluoresces ? fluorescenceCost(s, uv) : 0.0));
  };
  plan.relativeCost = cost(plan.integrator, plan.representation);
  plan.costOmitsGlassBranches =
      plan.integrator == "whitted" && plan.effects.found.has(Effect::Refraction);
  plan.cheapestCost = cost(plan.cheapestIntegrator, plan.cheapestRepresentation);
  return plan;
}

std::string planSummary(const RenderPlan& p) {
  std::ostringstream s;
  s << "plan: " << p.integrator << ", " << p.representation << " ("
    << formatSignificant(p.lambdaMin, 3) << "-" << formatSignificant(p.lambdaMax, 3)
    << " nm), depth " << p.maxDepth << "; effects: " << describeEffects(p.effects.needed)
    << (p.effects.listed ? " (listed)" : "") << "; est. cost "
    << formatSignificant(p.relativeCost, 2) << "x rgb path"
    << (p.costOmitsGlassBranches ? " (more through glass: whitted branches at each hit)" : "");
  if (!p.droppedWhy.empty()) s << "; drops " << p.droppedWhy;
  return s.str();
}

std::string planReport(const RenderPlan& p) {
  std::ostringstream s;
  s << "effects"
    << (p.effects.listed ? " (the scene lists: " + describeEffects(p.effects.needed) + ")" : "")
    << ":\n";
  for (const EffectFinding& f : p.effects.findings)
    s << "  " << (f.present ? "+ " : "- ") << effectName(f.effect) << ": " << f.why << "\n";
  s << "integrator:     " << p.integrator << " (" << p.integratorSource
    << "; automatic: " << p.cheapestIntegrator << ")\n";
  s << "representation: " << p.representation << " (" << p.representationSource
    << "; automatic: " << p.cheapestRepresentation << ")\n";
  s << "wavelengths:    " << formatSignificant(p.lambdaMin, 3) << "-"
    << formatSignificant(p.lambdaMax, 3) << " nm\n";
  s << "depth:          " << p.maxDepth << " (" << p.depthSource << ")\n";
  s << "estimated cost: " << formatSignificant(p.relativeCost, 2)
    << "x an rgb path-traced sample (automatic plan: " << formatSignificant(p.cheapestCost, 2)
    << "x)\n";
  if (p.costOmitsGlassBranches)
    s << "                not counting whitted's glass branches: it follows both the reflection "
         "and the refraction at every glass hit, up to 2^depth rays per pixel where glass is "
         "seen (on scenes/materials/glass.json about 5 times path's time per sample)\n";
  s << "dropped:        " << (p.droppedWhy.empty() ? "none" : p.droppedWhy) << "\n";
  return s.str();
}

}  // namespace prisme
