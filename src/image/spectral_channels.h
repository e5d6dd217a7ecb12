#pragma once
// Channel naming of "An OpenEXR Layout for Spectral Images" (Fichet, Pacanowski, Wilkie,
// JCGT 10(3), 2021), so spectral renders open in the authors' viewer and in other tools
// following it. Emissive (Stokes) channels are "S<k>.<value><unit>", reflective ones
// "T.<value><unit>"; '.' separates layers in EXR, hence the comma as decimal separator.
#include <optional>
#include <string>
#include <string_view>

namespace prisme {

struct ExrImage;

// "S0.<nm with six decimals>nm", e.g. 550 -> "S0.550,000000nm", 432.5 -> "S0.432,500000nm".
std::string emissiveChannelName(double nm);

// "T.<nm with six decimals>nm": the reflective channel of the layout, e.g. "T.550,000000nm".
std::string reflectiveChannelName(double nm);

// The wavelength in nm of an S0..S3 or T channel, or nullopt when name is not a spectral
// channel ("R", "S0.abc", "S4.550nm", ...). Besides "nm", any SI-prefixed metre or hertz
// unit the layout allows is accepted and converted ("0,55um", "545THz").
std::optional<double> parseSpectralChannel(std::string_view name);

// Header attributes the layout requires for emissive images: spectralLayoutVersion "1.0"
// and emissiveUnits "W.m^-2.sr^-1".
void addSpectralLayoutAttributes(ExrImage& image);

}  // namespace prisme
