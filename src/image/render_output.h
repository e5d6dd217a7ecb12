#pragma once
// Turns a finished render into files: a linear EXR (RGB in a working space, optional XYZ
// and Fichet spectral channels, metadata) and a display PNG through OpenColorIO.
#include <cstdint>
#include <map>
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
  bool reradiatedLayer = false;   // reradiated.R/G/B (and .X/Y/Z with xyzChannels)
  std::string plan;               // the render plan's summary, for the header (prisme:plan)
  float exposure = 0.0f;          // stops, applied to the display image only
  std::string display, view;      // empty: the config's defaults
};

ExrImage makeExr(const RenderResult& r, const SceneDescription& scene, const OutputOptions& o);
// 8-bit sRGB-display pixels of the render, through the OCIO config.
std::vector<uint8_t> makeDisplayImage(const RenderResult& r, const DisplayTransform& ocio,
                                      const OutputOptions& o);
std::string workingSpaceName(WorkingSpace w);

// 8-bit RGB display pixels and the PNG text chunks to store with them.
struct DisplayImage {
  std::vector<uint8_t> rgb;
  int width = 0, height = 0;
  std::map<std::string, std::string> text;
};

// Writes the files of one render as a unit: each goes to a hidden temporary beside its
// final name (AtomicOutput), and the renames into place follow only once every file is
// complete and fsync()ed, so a failed write leaves the files of an earlier run untouched
// and no temporary behind. A null image
// is not written. Throws prisme::Error naming the file that failed.
void writeRenderFiles(const std::string& exrPath, const ExrImage* exr, const std::string& pngPath,
                      const DisplayImage* png);

}  // namespace prisme
