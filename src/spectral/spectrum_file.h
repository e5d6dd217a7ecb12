#pragma once
// Reads the project's spectrum text format (see spectra/README.md): '#' header lines,
// then "wavelength value [value...]" rows with strictly increasing wavelengths.
// Commas are accepted as separators too, so two-column CSV files load unchanged.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace prisme {

struct SpectrumTable {
  std::string file;                           // where it came from, for messages
  std::map<std::string, std::string> header;  // "# key: value" lines
  std::vector<std::string> columnNames;       // value columns (from "# columns:"), may be empty
  std::vector<double> wavelengths;            // nm, strictly increasing
  std::vector<std::vector<double>> columns;   // columns[c][i] belongs to wavelengths[i]

  // The column called `name`, or the only one when the table has a single column.
  const std::vector<double>& column(std::string_view name) const;
};

// Throws prisme::Error naming file:line:column, the line and a caret for: a non-numeric or
// NaN/Inf field, a missing value, a negative wavelength, a wavelength not greater than the
// previous one, and a file without data.
SpectrumTable parseSpectrumTable(std::string_view text, const std::string& fileName);
SpectrumTable loadSpectrumTable(const std::string& path);

}  // namespace prisme
