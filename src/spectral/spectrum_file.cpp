#include "spectral/spectrum_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/file_text.h"
#include "core/text_fields.h"

namespace prisme {
namespace {

using Field = TextField;

std::vector<Field> splitFields(std::string_view line) {
  return prisme::splitFields(line, " \t,");
}

std::string trim(std::string_view s) {
  size_t b = s.find_first_not_of(" \t\r");
  size_t e = s.find_last_not_of(" \t\r");
  return b == std::string_view::npos ? std::string() : std::string(s.substr(b, e - b + 1));
}

// GCC 12 warns falsely (-Wrestrict) on "'" + std::string(...); a stream avoids it.
std::string quoted(std::string_view before, std::string_view text, std::string_view after) {
  std::ostringstream s;
  s << before << '\'' << text << '\'' << after;
  return s.str();
}

}  // namespace

const std::vector<double>& SpectrumTable::column(std::string_view name) const {
  for (size_t c = 0; c < columnNames.size() && c < columns.size(); ++c)
    if (columnNames[c] == name) return columns[c];
  if (columns.size() == 1) return columns[0];
  throw Error(file + ": error: no column '" + std::string(name) + "'");
}

SpectrumTable parseSpectrumTable(std::string_view text, const std::string& fileName) {
  SpectrumTable table;
  table.file = fileName;
  int lineNumber = 0;
  size_t pos = 0;
  size_t expectedValues = 0;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? text.npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    auto fail = [&](int column, const std::string& message) {
      throw Error(SourceLocation{fileName, lineNumber, column}, message, line);
    };
    std::string trimmed = trim(line);
    if (trimmed.empty()) continue;
    if (trimmed[0] == '#') {
      std::string body = trim(std::string_view(trimmed).substr(1));
      size_t colon = body.find(':');
      if (colon != std::string::npos) {
        std::string key = trim(std::string_view(body).substr(0, colon));
        std::string value = trim(std::string_view(body).substr(colon + 1));
        table.header[key] = value;
        if (key == "columns") {
          std::istringstream names(value);
          std::string name;
          names >> name;  // the wavelength column
          while (names >> name) table.columnNames.push_back(name);
        }
      }
      continue;
    }
    std::vector<Field> fields = splitFields(line);
    std::vector<double> numbers;
    for (const Field& f : fields) {
      double v = 0.0;
      auto [end, ec] = std::from_chars(f.text.data(), f.text.data() + f.text.size(), v);
      if (ec != std::errc() || end != f.text.data() + f.text.size())
        fail(f.column, quoted("", f.text, " is not a number"));
      if (!std::isfinite(v)) fail(f.column, quoted("value ", f.text, " is not finite"));
      numbers.push_back(v);
    }
    if (numbers.size() < 2)
      fail(static_cast<int>(line.size()) + 1, "missing value after the wavelength");
    if (table.wavelengths.empty()) {
      expectedValues = table.columnNames.empty() ? numbers.size() - 1 : table.columnNames.size();
      table.columns.assign(expectedValues, {});
    }
    if (numbers.size() - 1 != expectedValues) {
      int column = numbers.size() - 1 < expectedValues ? static_cast<int>(line.size()) + 1
                                                       : fields[expectedValues + 1].column;
      fail(column, "expected " + std::to_string(expectedValues) +
                       " value(s) after the wavelength, found " +
                       std::to_string(numbers.size() - 1));
    }
    if (numbers[0] < 0.0)
      fail(fields[0].column, "negative wavelength " + std::string(fields[0].text));
    if (!table.wavelengths.empty() && numbers[0] <= table.wavelengths.back()) {
      std::ostringstream m;
      m << "wavelength " << numbers[0] << " nm does not increase (previous "
        << table.wavelengths.back() << " nm)";
      fail(fields[0].column, m.str());
    }
    table.wavelengths.push_back(numbers[0]);
    for (size_t c = 0; c < expectedValues; ++c) table.columns[c].push_back(numbers[c + 1]);
  }
  if (table.wavelengths.empty())
    throw Error(SourceLocation{fileName, 0, 0}, "no spectral data in file");
  return table;
}

SpectrumTable loadSpectrumTable(const std::string& path) {
  FileText file = readFileText(path);
  if (!file.problem.empty())
    throw Error(SourceLocation{path}, "cannot read spectrum file: " + file.problem);
  return parseSpectrumTable(file.text, path);
}

}  // namespace prisme
