#pragma once
// Turns a finished render into files: a linear EXR (RGB in a working space, optional XYZ
// and Fichet spectral channels, metadata) and a display PNG through OpenColorIO.
#include <optional>
#include <string>

#include "image/display.h"
#include "image/exr_io.h"
#include "integrators/render.h"

namespace prisme {

enum class WorkingSpace { Rec709, AcesCg };

struct OutputOptions {
  WorkingSpace workingSpace = WorkingSpace::Rec709;
  bool xyzChannels = false;
  bool spectralChannels = false;  // full:STEP only
  float exposure = 0.0f;          // stops, applied to the display image only
  std::string display, view;      // empty: the config's defaults
};

ExrImage makeExr(const RenderResult& r, const SceneDescription& scene, const OutputOptions& o);
// 8-bit sRGB-display pixels of the render, through the OCIO config.
std::vector<uint8_t> makeDisplayImage(const RenderResult& r, const DisplayTransform& ocio,
                                      const OutputOptions& o);
std::string workingSpaceName(WorkingSpace w);

}  // namespace prisme
