#pragma once
// A measured bispectral reradiation (Donaldson) matrix D(λo, λi): the share of light
// arriving in the excitation band at λi that leaves in the emission band at λo, with
// ordinary reflectance on the diagonal and fluorescence below it (λo > λi, the Stokes
// shift). Read from the BFC text format of the BFC-450 bispectral spectrophotometer, as
// used by S. Gonzalez (RIT), "Evaluation of Bispectral Spectrophotometry for Accurate
// Colorimetry of Printing Materials"; the six matrices of that work ship in
// spectra/bispectral/ under their BSD licence.
//
// BFC layout: ten header lines; line 11 "oStart oEnd oStep nExcitation iStart iStep";
// line 12 "r:c:" and the excitation wavelengths; then one row per emission wavelength,
// starting with it, one value per excitation column; "EOD" ends the data.
//
// Measurements carry noise. Cleaning is explicit and counted: negative entries are
// clamped to 0, anti-Stokes entries (λo < λi) are zeroed.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/representation.h"

namespace prisme {

struct ReradiationCleaning {
  int negativeClamped = 0;  // entries below 0 set to 0
  double mostNegative = 0.0;
  int antiStokesZeroed = 0;  // non-zero entries with λo < λi set to 0
  double antiStokesSum = 0.0;
};

// The most energy out per energy in that a scene's matrix may have: a passive surface
// returns at most 1; the 2% over it is measurement noise, tolerated.
inline constexpr double kReradiationEnergyLimit = 1.02;

class ReradiationMatrix final : public BispectralFunction {
 public:
  // values[o][i]: emission row o, excitation column i; both grids uniform.
  ReradiationMatrix(std::string name, std::vector<double> emissionNm,
                    std::vector<double> excitationNm, std::vector<std::vector<double>> values);

  // Diagonal (emission == excitation): reflectance, interpolated along the measured
  // diagonal and held at its end values outside it. Elsewhere: reradiation density per nm
  // of excitation (D over the excitation band width), bilinear between the measured
  // off-diagonal entries, 0 for λo < λi and outside the measured emission range.
  double eval(double emissionNm, double excitationNm) const override;
  double reflectance(double nm) const;

  // Per excitation column, over the measured emission range: energy out per energy in
  // (reflectance + reradiation; ≤ 1 for a passive surface) and the quantum yield of the
  // absorbed light (reradiated photons per absorbed photon).
  double columnEnergy(size_t column) const;
  double quantumYield(size_t column) const;
  // The excitation column with the largest columnEnergy (none for an empty grid).
  std::optional<size_t> mostEnergeticColumn() const;
  // True when some excitation below `nm` is reradiated.
  bool excitedBelow(double nm) const override;

  const std::string& name() const { return name_; }
  const std::vector<double>& emission() const { return emission_; }
  const std::vector<double>& excitation() const { return excitation_; }
  double value(size_t o, size_t i) const { return values_[o][i]; }
  const ReradiationCleaning& cleaning() const { return cleaning_; }

 private:
  double offDiagonal(double o, double i) const;  // measured D, 0 on the diagonal
  std::string name_;
  std::vector<double> emission_, excitation_;
  std::vector<std::vector<double>> values_;
  std::vector<double> diagonalNm_, diagonal_;  // the measured diagonal
  double emissionStep_, excitationStep_;
  ReradiationCleaning cleaning_;
};

// Parses BFC text; every malformed line is an Error at file:line:column with the line and
// a caret. Cleans the matrix (see ReradiationCleaning).
ReradiationMatrix parseBfc(std::string_view text, const std::string& fileName);
// The six measured matrices shipped with prisme, by name ("ciba12", "textyell", ...;
// case-insensitive), or a BFC file by path.
const ReradiationMatrix& measuredReradiation(std::string_view name);
bool hasMeasuredReradiation(std::string_view name);
std::vector<std::string> measuredReradiationNames();
ReradiationMatrix loadBfc(const std::string& path);

}  // namespace prisme
