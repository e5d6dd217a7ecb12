#pragma once
// Scene-linear colour to display code values through OpenColorIO, so the user's studio
// config (via --ocio-config or $OCIO) decides how a render looks on screen, with a small
// built-in config for the common case of "an sRGB monitor, no config installed".
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace prisme {

class DisplayTransform {
 public:
  // Config built in code (OCIO 2.1 ships no built-in configs). Scene reference is
  // CIE XYZ D65; colour spaces "CIE-XYZ-D65", "Linear Rec.709 (sRGB)" (scene_linear),
  // "ACEScg", "ACES2065-1", "Raw"; display "sRGB" with views "Standard" (sRGB piecewise
  // encoding, no tone mapping) and "Raw".
  static DisplayTransform builtIn();
  // Throws prisme::Error with the path and OCIO's message when the file does not load
  // or does not validate.
  static DisplayTransform fromFile(const std::string& path);
  // path if given, else $OCIO if set and not empty, else builtIn().
  static DisplayTransform fromEnvironmentOr(const std::optional<std::string>& path);

  // Where the config came from: a file path or "<built-in>".
  const std::string& source() const;

  std::vector<std::string> colorSpaces() const;
  std::vector<std::string> displays() const;
  std::vector<std::string> views(const std::string& display) const;
  std::string defaultDisplay() const;
  std::string defaultView(const std::string& display) const;

  // Applies inputSpace -> (display, view) to width*height interleaved RGB floats and
  // returns the display code values unclamped (HDR displays exceed 1). Throws
  // prisme::Error listing the alternatives for an unknown display, view or colour space.
  std::vector<float> toDisplayFloat(const float* rgb, int width, int height,
                                    const std::string& inputSpace, const std::string& display,
                                    const std::string& view) const;
  // As toDisplayFloat, then clamped to [0,1] (NaN -> 0) and rounded to 8 bits.
  std::vector<std::uint8_t> toDisplay8(const float* rgb, int width, int height,
                                       const std::string& inputSpace, const std::string& display,
                                       const std::string& view) const;

  // Code value in [0,1] (NaN and below 0 -> 0, above 1 -> 1) to the nearest 8-bit level.
  static std::uint8_t quantize8(float v);

  // Throws the same errors as the validation done by the conversions.
  void checkDisplayView(const std::string& display, const std::string& view) const;

 private:
  struct Impl;
  explicit DisplayTransform(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

}  // namespace prisme
