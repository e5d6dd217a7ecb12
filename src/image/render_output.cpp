#include "image/render_output.h"

#include <filesystem>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "image/atomic_file.h"
#include "image/png_io.h"
#include "image/spectral_channels.h"
#include "spectral/colorimetry.h"

namespace prisme {

std::string workingSpaceName(WorkingSpace w) {
  return w == WorkingSpace::Rec709 ? "Linear Rec.709 (sRGB)" : "ACEScg";
}

namespace {

Mat3d toWorking(WorkingSpace w) {
  return w == WorkingSpace::Rec709 ? color::xyzToLinearSrgb() : color::xyzD65ToAcescg();
}

}  // namespace

ExrImage makeExr(const RenderResult& r, const SceneDescription& scene, const OutputOptions& o) {
  const Film& film = r.film;
  ExrImage img;
  img.width = film.width();
  img.height = film.height();
  const size_t n = static_cast<size_t>(img.width) * img.height;
  auto plane = [&](const std::string& name) -> std::vector<float>& {
    img.channelNames.push_back(name);
    img.channels.emplace_back(n, 0.0f);
    return img.channels.back();
  };
  // References into img.channels would dangle when it grows: reserve first.
  img.channels.reserve(12 + film.spectralChannels());
  Mat3d m = toWorking(o.workingSpace);
  std::vector<float>& R = plane("R");
  std::vector<float>& G = plane("G");
  std::vector<float>& B = plane("B");
  std::vector<float>* X = nullptr;
  std::vector<float>* Y = nullptr;
  std::vector<float>* Z = nullptr;
  if (o.xyzChannels) {
    X = &plane("X");
    Y = &plane("Y");
    Z = &plane("Z");
  }
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      size_t i = static_cast<size_t>(y) * img.width + x;
      Vec3d xyz = film.xyz(x, y);
      Vec3d rgb = m * xyz;
      R[i] = static_cast<float>(rgb.x);
      G[i] = static_cast<float>(rgb.y);
      B[i] = static_cast<float>(rgb.z);
      if (X) {
        (*X)[i] = static_cast<float>(xyz.x);
        (*Y)[i] = static_cast<float>(xyz.y);
        (*Z)[i] = static_cast<float>(xyz.z);
      }
    }
  if (o.reradiatedLayer && film.hasReradiatedLayer()) {
    std::vector<float>* layer[6] = {&plane("reradiated.R"),
                                    &plane("reradiated.G"),
                                    &plane("reradiated.B"),
                                    nullptr,
                                    nullptr,
                                    nullptr};
    if (o.xyzChannels) {
      layer[3] = &plane("reradiated.X");
      layer[4] = &plane("reradiated.Y");
      layer[5] = &plane("reradiated.Z");
    }
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        size_t i = static_cast<size_t>(y) * img.width + x;
        Vec3d xyz = film.reradiated(x, y), rgb = m * xyz;
        for (int c = 0; c < 3; ++c) {
          (*layer[c])[i] = static_cast<float>(rgb[c]);
          if (layer[3 + c]) (*layer[3 + c])[i] = static_cast<float>(xyz[c]);
        }
      }
    img.stringAttributes["prisme:reradiatedLayer"] =
        "reradiated.*: the part of R, G, B (X, Y, Z) that fluorescence moved from an "
        "excitation wavelength to a longer one; the rest is light that kept its wavelength";
  }
  if (o.spectralChannels && film.spectralChannels() > 0) {
    for (int c = 0; c < film.spectralChannels(); ++c) {
      std::vector<float>& p = plane(emissiveChannelName(r.wavelengths[c]));
      for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
          p[static_cast<size_t>(y) * img.width + x] = static_cast<float>(film.spectral(x, y, c));
    }
    addSpectralLayoutAttributes(img);
  }
  std::ostringstream wl;
  for (size_t i = 0; i < r.wavelengths.size(); ++i) wl << (i ? " " : "") << r.wavelengths[i];
  auto& a = img.stringAttributes;
  a["prisme:version"] = PRISME_VERSION;
  a["prisme:representation"] = r.representation;
  a["prisme:integrator"] = r.integrator.empty() ? "path" : r.integrator;
  a["prisme:wavelengths"] =
      r.representation.rfind("hero", 0) == 0 ? "stochastic (per path)" : wl.str();
  a["prisme:spp"] = std::to_string(r.spp);
  a["prisme:seed"] = std::to_string(r.seed);
  a["prisme:sampler"] = std::string(samplerName(r.sampler));
  a["prisme:renderSeconds"] = std::to_string(r.seconds);
  // By absolute path: tools that read the scene back (prisme diff's white point) run from
  // other directories.
  std::error_code ec;
  a["prisme:scene"] = std::filesystem::is_regular_file(scene.file, ec)
                          ? std::filesystem::absolute(scene.file, ec).lexically_normal().string()
                          : scene.file;
  a["prisme:workingSpace"] = workingSpaceName(o.workingSpace);
  a["prisme:nonFiniteSamples"] = std::to_string(r.stats.nonFiniteSamples);
  a["prisme:droppedEffects"] = r.droppedEffects.empty() ? "none" : r.droppedEffects;
  if (!o.plan.empty()) a["prisme:plan"] = o.plan;
  a["prisme:units"] = "radiance; Y = integral of L ybar / integral of ybar (W m^-2 sr^-1 nm^-1)";
  return img;
}

std::vector<uint8_t> makeDisplayImage(const RenderResult& r, const DisplayTransform& ocio,
                                      const OutputOptions& o) {
  const Film& film = r.film;
  std::vector<float> rgb(static_cast<size_t>(film.width()) * film.height() * 3);
  float gain = std::exp2(o.exposure);
  Mat3d m = color::xyzToLinearSrgb();
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      Vec3d v = m * film.xyz(x, y);
      size_t i = (static_cast<size_t>(y) * film.width() + x) * 3;
      for (int c = 0; c < 3; ++c) rgb[i + c] = static_cast<float>(v[c]) * gain;
    }
  std::string display = o.display.empty() ? ocio.defaultDisplay() : o.display;
  std::string view = o.view.empty() ? ocio.defaultView(display) : o.view;
  return ocio.toDisplay8(rgb.data(), film.width(), film.height(), "Linear Rec.709 (sRGB)", display,
                         view);
}

void writeRenderFiles(const std::string& exrPath, const ExrImage* exr, const std::string& pngPath,
                      const DisplayImage* png) {
  // Every temporary is written and made durable first; only then are they renamed into
  // place. If any write fails, the destructors remove every temporary and every earlier
  // file stays as it was.
  std::optional<AtomicOutput> exrOut, pngOut;
  if (exr && png &&
      std::filesystem::absolute(exrPath).lexically_normal() ==
          std::filesystem::absolute(pngPath).lexically_normal())
    throw Error("cannot write the EXR and the PNG both to '" + pngPath + "'");
  if (exr) exrOut.emplace(exrPath);
  if (png) pngOut.emplace(pngPath);
  if (exr) writeExr(*exrOut, *exr);
  if (png) writePng8(*pngOut, png->rgb.data(), png->width, png->height, png->text);
  if (exrOut) exrOut->finish();
  if (pngOut) pngOut->finish();
  if (exrOut) exrOut->publish();
  if (pngOut) pngOut->publish();
}

}  // namespace prisme
