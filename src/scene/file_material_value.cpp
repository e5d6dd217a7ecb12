#include "scene/file_material_value.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "core/input_files.h"
#include "scene/spectrum_value.h"
#include "scene/texture_options.h"
#include "spectral/rgb_upsampling.h"
#include "textures/image_file.h"
#include "textures/texel_file.h"

namespace prisme {
namespace {

std::string num(float x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string formatRgb(const Vec3& c) {
  std::ostringstream s;
  s << "[" << c.x << ", " << c.y << ", " << c.z << "]";
  return s.str();
}

CurvePtr reflectance(const Vec3& rgb, const std::string& what, const std::string& name,
                     const SourceLocation& where) {
  for (int i = 0; i < 3; ++i)
    if (!(rgb[i] >= 0.0f && rgb[i] <= 1.0f))
      throw Error(where, "material '" + name + "': " + what + " " + formatRgb(rgb) +
                             " must lie in [0, 1] (a surface cannot reflect more light than "
                             "it receives)");
  return std::make_shared<RgbAlbedoCurve>(Vec3d(rgb));
}

// Where a material's value is stated: in the mesh file, which its textures are relative to,
// and at a line of it (or of its MTL library) when the format has lines, which messages show.
struct ValueSite {
  SourceLocation file;  // the mesh file
  SourceLocation at;    // the statement, or the mesh file
  std::string line;     // the statement's line, or ""
};
ValueSite fileSite(const SourceLocation& where) {
  return {where, where, ""};
}

// A texture a mesh file names, relative to the file, held whole or tiled by the rule a
// scene's textures follow (README, "Textures", Memory), each texel `scalarOf` its decoded RGB
// for a scalar image; errors, at the statement, name the material, the texture as the file
// writes it and where that resolved to.
struct FileTexture {
  std::filesystem::path path;
  std::string file, what, name;
  ValueSite site;

  Error fail(const std::string& why) const {
    return Error(site.at,
                 "material '" + name + "': " + what + " '" + file + "' (resolved to " +
                     displayPath(path) + "): " + why,
                 site.line);
  }
  Error nonFinite(size_t count) const {
    return fail(std::to_string(count) + " texels are not finite (NaN or Inf)");
  }

  template <class Image>
  bool tiled(TextureEncoding encoding) const {
    TextureFileInfo info;
    try {
      info = probeTextureFile(path.string(), encoding);
    } catch (const Error& e) {
      throw fail(e.what());
    }
    return holdsTiled(info.width, info.height,
                      Image::residentBytes(info.width, info.height, false));
  }
  // make(file, nonFinite): the tiled image, or null with nonFinite set.
  template <class Image, class Make>
  std::shared_ptr<const Image> readTiled(TextureEncoding encoding, Make&& make) const {
    std::shared_ptr<const Image> image;
    size_t bad = 0;
    try {
      image = make(std::make_shared<const TexelFile>(path.string(), encoding), bad);
    } catch (const Error& e) {
      throw fail(e.what());
    }
    if (!image) throw nonFinite(bad);
    return image;
  }
  DecodedImage read(TextureEncoding encoding) const {
    DecodedImage d;
    try {
      d = readTextureFile(path.string(), encoding);
    } catch (const Error& e) {
      throw fail(e.what());
    }
    if (d.nonFinite > 0) throw nonFinite(d.nonFinite);
    return d;
  }
};

FileTexture fileTexture(const std::string& file, const std::string& what, const std::string& name,
                        const ValueSite& site) {
  std::filesystem::path path = std::filesystem::path(site.file.file).parent_path() / file;
  recordInputFile(path);
  return {path, file, what, name, site};
}

// A colour texture times `factor` (in [0, 1]), and the curve that stands for it where one is
// needed: its mean colour, as a scene's textured kd has.
TexturePtr colourTexture(const std::string& file, TextureEncoding encoding, const Vec3& factor,
                         TextureMapping mapping, const std::string& what, const std::string& name,
                         const ValueSite& site, CurvePtr& mean) {
  const FileTexture f = fileTexture(file, what, name, site);
  auto t = std::make_shared<SpectrumTexture>();
  t->kind = SpectrumTexture::Kind::Image;
  t->mapping = mapping;
  if (f.tiled<TextureImage>(encoding)) {
    t->image = f.readTiled<TextureImage>(
        encoding, [&](std::shared_ptr<const TexelFile> texels, size_t& nonFinite) {
          return TextureImage::tiled(std::move(texels), factor, false, nonFinite);
        });
  } else {
    DecodedImage d = f.read(encoding);
    for (Vec3& c : d.rgb) c *= factor;
    t->image = std::make_shared<const TextureImage>(d.width, d.height, std::move(d.rgb), false);
  }
  Vec3 m = t->image->meanRgb();
  mean = m.x == m.y && m.y == m.z ? CurvePtr(std::make_shared<ConstantCurve>(m.x))
                                  : CurvePtr(std::make_shared<RgbAlbedoCurve>(Vec3d(m)));
  return t;
}

FloatTexturePtr scalarTexture(const std::string& file, int channel, float factor, FloatRemap remap,
                              TextureMapping mapping, const std::string& what,
                              const std::string& name, const ValueSite& site) {
  // Rec. 709 luminance for -imfchan l (MTL's default for scalar maps), else the channel.
  auto scalarOf = [channel, factor](const Vec3& c) {
    return factor *
           (channel < 0
                ? (c.x == c.y && c.y == c.z ? c.x : 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z)
                : c[channel]);
  };
  const FileTexture f = fileTexture(file, what, name, site);
  auto t = std::make_shared<FloatTexture>();
  t->kind = FloatTexture::Kind::Image;
  t->mapping = mapping;
  t->remap = remap;
  if (f.tiled<ScalarImage>(TextureEncoding::Linear)) {
    t->image = f.readTiled<ScalarImage>(
        TextureEncoding::Linear, [&](std::shared_ptr<const TexelFile> texels, size_t& nonFinite) {
          return ScalarImage::tiled(std::move(texels), scalarOf, false, nonFinite);
        });
    return t;
  }
  DecodedImage d = f.read(TextureEncoding::Linear);
  std::vector<float> values(d.rgb.size());
  for (size_t i = 0; i < values.size(); ++i) values[i] = scalarOf(d.rgb[i]);
  t->image = std::make_shared<const ScalarImage>(d.width, d.height, std::move(values), false);
  return t;
}

TextureMapping mapping(const ObjMaterial::Map& map) {
  return {map.scale, map.offset};
}

// Where the MTL states `keyword` for material m, or the mesh file when it does not.
ValueSite mtlSite(const ObjMaterial& m, const std::string& keyword, const SourceLocation& where) {
  auto it = m.sites.find(keyword);
  if (it == m.sites.end()) return fileSite(where);
  return {where, it->second.at, it->second.line};
}

// "file:line:column: " of the statement, for a warning (which has no caret); nothing for
// a value without a line, whose warning names its material alone.
std::string warningPrefix(const ValueSite& site) {
  return site.at.line == 0 ? "" : locationPrefix(site.at);
}

// map_Kd times Kd (MTL specification); `kd` replaced by the texture's mean.
TexturePtr mapKd(const ObjMaterial& m, const Vec3& kd, const std::string& name,
                 const SourceLocation& where, CurvePtr& mean) {
  if (m.mapKd.file.empty()) return nullptr;
  return colourTexture(m.mapKd.file, TextureEncoding::Auto, kd, mapping(m.mapKd), "map_Kd", name,
                       mtlSite(m, "map_Kd", where), mean);
}

}  // namespace

MaterialDescription gltfMaterial(const MeshFileMaterial& m, const std::string& name,
                                 const SourceLocation& where, std::vector<std::string>& warnings) {
  MaterialDescription d;
  d.name = name;
  d.where = where;
  if (m.metallic > 0.0f && m.metallic < 1.0f)
    warnings.push_back("material '" + name + "': metallic " + num(m.metallic) + " is rendered as " +
                       (m.metallic < 0.5f ? "0 (lambert)" : "1 (metal)") +
                       "; prisme maps only the two ends of glTF's metallic factor");
  if (!(m.roughness >= 0.0f && m.roughness <= 1.0f))
    throw Error(where, "material '" + name + "': roughness " + num(m.roughness) +
                           " must lie in [0, 1] (glTF 2.0 roughnessFactor)");
  CurvePtr base = reflectance(m.baseColor, "baseColorFactor", name, where);
  // The spec's base colour texture is sRGB-encoded and multiplies baseColorFactor.
  TexturePtr baseTexture;
  if (!m.baseColorTexture.empty())
    baseTexture = colourTexture(m.baseColorTexture, TextureEncoding::Srgb, m.baseColor, {},
                                "baseColorTexture", name, fileSite(where), base);
  if (m.metallic < 0.5f) {
    d.type = MaterialType::Lambert;
    d.kd = base;
    d.kdTexture = baseTexture;
    if (!m.metallicRoughnessTexture.empty())
      warnings.push_back("material '" + name + "': metallicRoughnessTexture '" +
                         m.metallicRoughnessTexture +
                         "' is not read: the lambert it maps to has no roughness");
  } else {
    d.type = MaterialType::CookTorrance;
    d.kd = std::make_shared<ConstantCurve>(0.0);
    d.ks = base;
    d.ksTexture = baseTexture;
    d.distribution = MaterialDescription::Distribution::Ggx;
    d.fresnel = MaterialDescription::Fresnel::One;
    d.alphaX = d.alphaY = m.roughness * m.roughness;
    if (!m.metallicRoughnessTexture.empty()) {
      // Roughness is the texture's linear G channel times roughnessFactor, and α its square.
      FloatTexturePtr t =
          scalarTexture(m.metallicRoughnessTexture, 1, m.roughness, FloatRemap::Square, {},
                        "metallicRoughnessTexture", name, fileSite(where));
      if (!(t->minValue() >= 0.0f && t->maxValue() <= 1.0f))
        throw Error(where, "material '" + name + "': metallicRoughnessTexture '" +
                               m.metallicRoughnessTexture +
                               "' gives a roughness outside [0, 1] (glTF 2.0: its G channel)");
      d.alphaXTexture = d.alphaYTexture = t;
      d.alphaX = d.alphaY = t->maxValue();
      warnings.push_back("material '" + name + "': the metallic (B) channel of '" +
                         m.metallicRoughnessTexture +
                         "' is not read; metallicFactor alone chooses the model");
    }
  }
  d.ka = d.type == MaterialType::Lambert ? d.kd : d.ks;
  d.kaTexture = baseTexture;
  // What the file asks for and the material cannot show is said, not dropped in silence.
  if (m.emissive.x > 0.0f || m.emissive.y > 0.0f || m.emissive.z > 0.0f)
    warnings.push_back("material '" + name + "': emissiveFactor " + num(m.emissive.x) + " " +
                       num(m.emissive.y) + " " + num(m.emissive.z) +
                       " is not rendered: a mesh file's materials do not emit; give the shape "
                       "an \"emission\" in the scene");
  if (m.opacity < 1.0f)
    warnings.push_back("material '" + name + "': the base colour's alpha " + num(m.opacity) +
                       " is not rendered: the surface is opaque");
  return d;
}

MaterialDescription mtlMaterial(const ObjMaterial& m, const std::string& name,
                                const SourceLocation& where, std::vector<std::string>& warnings) {
  MaterialDescription d;
  d.name = name;
  d.where = where;
  const int illum = m.illum;
  const bool specular = m.ks.x > 0.0f || m.ks.y > 0.0f || m.ks.z > 0.0f;
  if (illum == 3 || illum == 5 || illum == 8) {
    d.type = MaterialType::Mirror;
    d.reflectance =
        specular ? reflectance(m.ks, "Ks", name, where) : std::make_shared<ConstantCurve>(1.0);
  } else if (illum == 4 || illum == 6 || illum == 7 || illum == 9) {
    d.type = MaterialType::Dielectric;
    float eta = m.ni;
    if (!(eta > 1.0f && std::isfinite(eta))) {
      warnings.push_back(warningPrefix(mtlSite(m, m.sites.count("Ni") ? "Ni" : "illum", where)) +
                         "material '" + name + "': illum " + std::to_string(illum) +
                         " is glass but Ni is " + num(m.ni) + "; using eta 1.5");
      eta = 1.5f;
    }
    d.eta = std::make_shared<ConstantCurve>(eta);
    d.alphaX = d.alphaY = 0.0f;
  } else if (specular) {
    d.type = MaterialType::BlinnPhong;
    Vec3 kd = m.kd, ks = m.ks;
    const float sum = std::max({kd.x + ks.x, kd.y + ks.y, kd.z + ks.z});
    if (sum > 1.0f) {
      // MTL files routinely give Kd 0.8 and Ks 0.5; energy-conserving Blinn-Phong would
      // reflect more than it receives, so both shrink by the same factor.
      kd /= sum, ks /= sum;
      warnings.push_back(warningPrefix(mtlSite(m, "Ks", where)) + "material '" + name +
                         "': Kd + Ks reaches " + num(sum) + "; both are scaled by 1/" + num(sum) +
                         " so that blinn_phong conserves energy");
    }
    d.kd = reflectance(kd, "Kd", name, where);
    d.ks = reflectance(ks, "Ks", name, where);
    if (!(m.ns >= 0.0f && std::isfinite(m.ns)))
      throw Error(where, "material '" + name + "': Ns " + num(m.ns) + " must be >= 0");
    d.exponent = m.ns;
    d.kdTexture = mapKd(m, kd, name, where, d.kd);
    if (!m.mapNs.file.empty()) {
      // A scalar map multiplies Ns (MTL specification, map_Ns).
      const ValueSite nsSite = mtlSite(m, "map_Ns", where);
      const char c = m.mapNs.channel;
      FloatTexturePtr t =
          scalarTexture(m.mapNs.file,
                        c == 'r'   ? 0
                        : c == 'g' ? 1
                        : c == 'b' ? 2
                                   : -1,
                        m.ns, FloatRemap::None, mapping(m.mapNs), "map_Ns", name, nsSite);
      if (!(t->minValue() >= 0.0f && std::isfinite(t->maxValue())))
        throw Error(nsSite.at,
                    "material '" + name + "': map_Ns '" + m.mapNs.file +
                        "' gives an exponent below 0 or not finite",
                    nsSite.line);
      d.exponentTexture = t;
      d.exponent = t->maxValue();
    }
  } else {
    d.type = MaterialType::Lambert;
    d.kd = reflectance(m.kd, "Kd", name, where);
    d.kdTexture = mapKd(m, m.kd, name, where, d.kd);
  }
  const bool hasKd = d.type == MaterialType::Lambert || d.type == MaterialType::BlinnPhong;
  if (!m.mapKd.file.empty() && !hasKd)
    warnings.push_back(warningPrefix(mtlSite(m, "map_Kd", where)) + "material '" + name +
                       "': map_Kd '" + m.mapKd.file + "' is not read: the " +
                       (d.type == MaterialType::Mirror ? "mirror" : "glass") +
                       " it maps to has no diffuse colour");
  if (!m.mapNs.file.empty() && d.type != MaterialType::BlinnPhong)
    warnings.push_back(warningPrefix(mtlSite(m, "map_Ns", where)) + "material '" + name +
                       "': map_Ns '" + m.mapNs.file +
                       "' is not read: the model it maps to has no exponent");
  // What the file asks for and the material cannot show is said, not dropped in silence.
  if (m.ke.x > 0.0f || m.ke.y > 0.0f || m.ke.z > 0.0f)
    warnings.push_back(warningPrefix(mtlSite(m, "Ke", where)) + "material '" + name +
                       "': Ke (emission) " + num(m.ke.x) + " " + num(m.ke.y) + " " + num(m.ke.z) +
                       " is not rendered: a mesh file's materials do not emit; give the shape "
                       "an \"emission\" in the scene");
  if (m.dissolve < 1.0f)
    warnings.push_back(warningPrefix(mtlSite(m, m.sites.count("d") ? "d" : "Tr", where)) +
                       "material '" + name + "': d (dissolve) " + num(m.dissolve) +
                       " is not rendered: the surface is opaque");
  if (d.kd) {
    d.ka = d.kd;
    d.kaTexture = d.kdTexture;
  }
  return d;
}

}  // namespace prisme
