// Texture: imagemap, checkerboard, scale and constant in the texture syntax the scene loader
// shares with prisme's own scenes (a texture object where a reflectance goes).
#include <cctype>

#include "scene/pbrt/pbrt_converter.h"

namespace prisme::pbrt {

void Converter::texture(const std::string& name, const std::string& kind, const std::string& cls,
                        const ParamList& params, const Loc& at) {
  const bool isFloat = kind == "float";
  const std::string what = "Texture \"" + name + "\" \"" + cls + "\"";
  std::optional<JsonOut> result;
  auto uv = [&](JsonOut& t) {
    std::string mapping = params.getString("mapping", "uv");
    if (mapping != "uv")
      unsupported(at, what + "/mapping",
                  what + ": mapping \"" + mapping + "\" is not supported; uv used");
    double su = params.getFloat("uscale", 1.0), sv = params.getFloat("vscale", 1.0);
    double du = params.getFloat("udelta", 0.0), dv = params.getFloat("vdelta", 0.0);
    if (su != 1.0 || sv != 1.0) t.set("uv_scale", JsonOut::numbers({su, sv}));
    if (du != 0.0 || dv != 0.0) t.set("uv_offset", JsonOut::numbers({du, dv}));
  };
  if (cls == "imagemap") {
    JsonOut t;
    std::string file = params.getString("filename", "");
    if (file.empty()) throw at.error(what + " needs \"string filename\"");
    t.set("texture", assetPath(file));
    double scale = params.getFloat("scale", 1.0);
    if (scale != 1.0) t.set("scale", scale);
    uv(t);
    std::string wrap = params.getString("wrap", "repeat");
    if (wrap == "repeat" || wrap == "black" || wrap == "clamp")
      t.set("wrap", wrap);
    else
      unsupported(params.find("wrap")->loc, what + "/wrap",
                  what + ": wrap \"" + wrap + "\" is not supported; repeat used");
    std::string filter = params.getString("filter", "bilinear");
    if (filter == "point")
      t.set("filter", "nearest");
    else if (filter == "bilinear" || filter == "trilinear")
      t.set("filter", filter);
    else if (filter == "ewa")
      t.set("filter", "trilinear");  // the closest MIP filter prisme has
    else
      unsupported(params.find("filter")->loc, what + "/filter",
                  what + ": filter \"" + filter + "\" is unknown; bilinear used");
    // pbrt-v4 decodes a .png as sRGB unless told otherwise, float textures too; prisme's
    // scalar textures are linear by default, so the importer says so.
    const Param* e = params.find("encoding");
    if (isFloat && !e) {
      std::string lower = file;
      for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".png") == 0)
        t.set("encoding", "srgb");
    }
    if (e) {
      std::string enc = params.getString("encoding", "");
      if (enc == "sRGB")
        t.set("encoding", "srgb");
      else if (enc == "linear")
        t.set("encoding", "linear");
      else
        unsupported(e->loc, what + "/encoding",
                    what + ": encoding \"" + enc + "\" is not supported; the file's default used");
    }
    if (params.getBool("invert", false))
      unsupported(params.find("invert")->loc, what + "/invert",
                  what + ": invert is not supported; skipped");
    // pbrt-v4's float image textures read the first channel (MIPMap::Texel<Float>).
    if (isFloat) t.set("channel", "r");
    result = t;
  } else if (cls == "checkerboard") {
    if (params.getInt("dimension", 2) != 2)
      unsupported(at, what + "/dimension", what + ": only the 2D checkerboard is supported");
    JsonOut pair = JsonOut::array();
    bool ok = true;
    for (const char* key : {"tex1", "tex2"}) {
      const Param* p = params.find(key);
      if (p && p->type == "texture") {
        unsupported(p->loc, what + "/" + key,
                    what +
                        ": a texture inside a checkerboard is not "
                        "supported; skipped");
        ok = false;
      } else {
        std::optional<JsonOut> v = p ? spectrum(*p, what) : JsonOut(key[3] == '1' ? 1.0 : 0.0);
        ok = ok && v;
        if (v) pair.push(*v);
      }
    }
    if (ok) {
      JsonOut t;
      t.set("checkerboard", pair);
      uv(t);
      result = t;
    }
  } else if (cls == "scale" || cls == "constant") {
    std::optional<JsonOut> base = textured(params, cls == "scale" ? "tex" : "value", what, isFloat);
    if (!base) base = JsonOut(1.0);
    double s = 1.0;
    if (cls == "scale") {
      const Param* sp = params.find("scale");
      if (sp && sp->type == "texture") {
        unsupported(sp->loc, what + "/scale", what + ": a textured scale is not supported");
        base.reset();
      } else {
        s = params.getFloat("scale", 1.0);
      }
    }
    if (base && base->isObject() && base->find("texture")) {
      const JsonOut* old = base->find("scale");
      if (old && old->isNumber())
        base->set("scale", old->number() * s);
      else if (!old)
        base->set("scale", s);
      else
        base.reset();
      result = base;
    } else if (base && base->isNumber()) {
      result = JsonOut(base->number() * s);
    } else if (base && base->isArray() && base->items().size() == 3 &&
               base->items()[0].isNumber()) {
      result = JsonOut::numbers({base->items()[0].number() * s, base->items()[1].number() * s,
                                 base->items()[2].number() * s});
    } else if (base) {
      unsupported(at, what, what + ": this combination is not supported; skipped");
    }
  } else {
    unsupported(at, "Texture/" + cls, "texture class \"" + cls + "\" is not supported; skipped");
    for (const Param& p : params.params) p.used = true;
  }
  reportUnused(params, what);
  textures_[isFloat ? 1 : 0][name] = result;
}

}  // namespace prisme::pbrt
