#include "spectral/reradiation_matrix.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "core/error.h"
#include "core/file_text.h"
#include "core/text_fields.h"
#include "spectral/embedded_data.h"

namespace prisme {
namespace {

// Rows or columns a BFC grid may declare (the BFC-450 measures 41 x 49).
constexpr int kMaxGridSize = 10000;
constexpr double kMaxWavelengthNm = 1e5;  // 100 µm

// A number from the file for a message, in the shortest of fixed and exponent notation.
std::string shortNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

using Token = TextField;

std::vector<Token> tokens(std::string_view line) {
  return splitFields(line, " \t");
}

class BfcReader {
 public:
  BfcReader(std::string_view text, std::string file) : file_(std::move(file)) {
    size_t pos = 0;
    while (pos <= text.size()) {
      size_t end = text.find('\n', pos);
      std::string_view line =
          text.substr(pos, end == std::string_view::npos ? text.size() - pos : end - pos);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back(line);
      if (end == std::string_view::npos) break;
      pos = end + 1;
    }
  }

  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    std::string_view text = line >= 1 && line <= static_cast<int>(lines_.size())
                                ? lines_[line - 1]
                                : std::string_view();
    throw Error(SourceLocation{file_, line, column}, message, text);
  }

  double number(int line, const Token& t, const char* what) const {
    std::string s(t.text);
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v)) {
      // A byte that is not text (a NUL would end the message) is shown as '?'.
      std::string shown = s;
      bool binary = false;
      for (char& c : shown)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          c = '?';
          binary = true;
        }
      fail(line, t.column,
           std::string(what) + " '" + shown + "' is not a finite number" +
               (binary ? " (it holds bytes that are not text: is this a BFC text file?)" : ""));
    }
    return v;
  }

  ReradiationMatrix read() {
    const int headerLine = 11;
    if (static_cast<int>(lines_.size()) < headerLine + 1)
      fail(static_cast<int>(lines_.size()), 0,
           "a BFC file has ten header lines, the grid line and the excitation line; this one "
           "ends after " +
               std::to_string(lines_.size()) + " lines");
    std::vector<Token> grid = tokens(lines_[headerLine - 1]);
    if (grid.size() != 6)
      fail(headerLine, 1,
           "expected the grid 'emissionStart emissionEnd emissionStep excitationCount "
           "excitationStart excitationStep' (6 numbers), found " +
               std::to_string(grid.size()) + " fields");
    double g[6];
    for (int k = 0; k < 6; ++k) g[k] = number(headerLine, grid[k], "grid value");
    const double oStart = g[0], oEnd = g[1], oStep = g[2], iStart = g[4], iStep = g[5];
    if (!(oStep > 0) || !(iStep > 0) || !(oEnd >= oStart) || g[3] < 1 || g[3] != std::floor(g[3]))
      fail(headerLine, 1, "the grid needs positive steps, end >= start and a whole column count");
    // Checked in double before any conversion to int (out of range it is undefined; a fuzzed
    // column count of 6.7e103 was): a bispectral grid has tens of rows and columns.
    const double emissionRows = std::round((oEnd - oStart) / oStep) + 1.0;
    if (g[3] > kMaxGridSize || !(emissionRows <= kMaxGridSize))
      fail(headerLine, 1,
           "the grid asks for " + shortNumber(emissionRows) + " emission rows and " +
               shortNumber(g[3]) + " excitation columns; at most " + std::to_string(kMaxGridSize) +
               " of each are read");
    // Wavelengths in nm: positive, and (generously) no further than the far infrared.
    const double iEnd = iStart + (g[3] - 1.0) * iStep;
    if (!(oStart > 0.0) || !(iStart > 0.0) || !(oEnd <= kMaxWavelengthNm) ||
        !(iEnd <= kMaxWavelengthNm))
      fail(headerLine, 1,
           "the grid's wavelengths (emission " + shortNumber(oStart) + " to " + shortNumber(oEnd) +
               " nm, excitation " + shortNumber(iStart) + " to " + shortNumber(iEnd) +
               " nm) must lie in (0, " + shortNumber(kMaxWavelengthNm) + "] nm");
    const int nExcitation = static_cast<int>(g[3]);
    const int nEmission = static_cast<int>(emissionRows);

    std::vector<Token> exc = tokens(lines_[headerLine]);
    if (exc.empty() || exc[0].text != "r:c:")
      fail(headerLine + 1, 1, "expected 'r:c:' and the excitation wavelengths");
    if (static_cast<int>(exc.size()) != nExcitation + 1)
      fail(headerLine + 1, exc.back().column,
           "expected " + std::to_string(nExcitation) + " excitation wavelengths, found " +
               std::to_string(exc.size() - 1));
    std::vector<double> excitation;
    for (int k = 0; k < nExcitation; ++k) {
      double nm = number(headerLine + 1, exc[k + 1], "excitation wavelength");
      if (std::abs(nm - (iStart + k * iStep)) > 1e-6)
        fail(headerLine + 1, exc[k + 1].column,
             "excitation wavelength " + std::string(exc[k + 1].text) +
                 " does not follow the grid (" + shortNumber(iStart + k * iStep) + " expected)");
      excitation.push_back(nm);
    }

    std::vector<double> emission;
    std::vector<std::vector<double>> values;
    int line = headerLine + 2;
    for (; line <= static_cast<int>(lines_.size()); ++line) {
      std::vector<Token> t = tokens(lines_[line - 1]);
      if (t.empty() && line == static_cast<int>(lines_.size())) {
        line = static_cast<int>(lines_.size()) + 1;  // the final line ending
        break;
      }
      if (t.empty()) fail(line, 1, "empty line inside the data (missing 'EOD'?)");
      if (t[0].text == "EOD") break;
      const int row = static_cast<int>(emission.size());
      if (row >= nEmission)
        fail(line, 1,
             "more emission rows than the grid's " + std::to_string(nEmission) +
                 " (missing 'EOD'?)");
      double nm = number(line, t[0], "emission wavelength");
      if (std::abs(nm - (oStart + row * oStep)) > 1e-6)
        fail(line, t[0].column,
             "emission wavelength " + std::string(t[0].text) + " does not follow the grid (" +
                 shortNumber(oStart + row * oStep) + " expected)");
      if (static_cast<int>(t.size()) != nExcitation + 1)
        fail(line, t.back().column,
             "expected " + std::to_string(nExcitation) + " values after the wavelength, found " +
                 std::to_string(t.size() - 1));
      std::vector<double> r;
      for (int k = 0; k < nExcitation; ++k) r.push_back(number(line, t[k + 1], "value"));
      emission.push_back(nm);
      values.push_back(std::move(r));
    }
    if (line > static_cast<int>(lines_.size()))
      fail(static_cast<int>(lines_.size()), 1, "the data ends without 'EOD'");
    if (static_cast<int>(emission.size()) != nEmission)
      fail(line, 1,
           "'EOD' after " + std::to_string(emission.size()) + " emission rows; the grid has " +
               std::to_string(nEmission));
    std::string name = file_;
    size_t slash = name.find_last_of('/');
    if (slash != std::string::npos) name = name.substr(slash + 1);
    return ReradiationMatrix(name, std::move(emission), std::move(excitation), std::move(values));
  }

 private:
  std::string file_;
  std::vector<std::string_view> lines_;
};

double lerp(double a, double b, double t) {
  return a + (b - a) * t;
}

// Position of x on a uniform grid: index of the cell and the fraction inside it, clamped.
void locate(const std::vector<double>& grid, double step, double x, size_t& k, double& t) {
  double u = (x - grid.front()) / step;
  if (u <= 0.0) {
    k = 0;
    t = 0.0;
  } else if (u >= static_cast<double>(grid.size() - 1)) {
    k = grid.size() >= 2 ? grid.size() - 2 : 0;
    t = grid.size() >= 2 ? 1.0 : 0.0;
  } else {
    k = static_cast<size_t>(u);
    t = u - static_cast<double>(k);
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

ReradiationMatrix::ReradiationMatrix(std::string name, std::vector<double> emissionNm,
                                     std::vector<double> excitationNm,
                                     std::vector<std::vector<double>> values)
    : name_(std::move(name)),
      emission_(std::move(emissionNm)),
      excitation_(std::move(excitationNm)),
      values_(std::move(values)) {
  emissionStep_ = emission_.size() > 1 ? emission_[1] - emission_[0] : 1.0;
  excitationStep_ = excitation_.size() > 1 ? excitation_[1] - excitation_[0] : 1.0;
  for (size_t o = 0; o < emission_.size(); ++o)
    for (size_t i = 0; i < excitation_.size(); ++i) {
      double& v = values_[o][i];
      if (v < 0.0) {
        ++cleaning_.negativeClamped;
        cleaning_.mostNegative = std::min(cleaning_.mostNegative, v);
        v = 0.0;
      }
      if (emission_[o] < excitation_[i] - 1e-9 && v > 0.0) {
        ++cleaning_.antiStokesZeroed;
        cleaning_.antiStokesSum += v;
        v = 0.0;
      }
    }
  // The diagonal exists where both grids have the wavelength.
  for (size_t o = 0; o < emission_.size(); ++o)
    for (size_t i = 0; i < excitation_.size(); ++i)
      if (std::abs(emission_[o] - excitation_[i]) < 1e-9) {
        diagonalNm_.push_back(emission_[o]);
        diagonal_.push_back(values_[o][i]);
      }
}

double ReradiationMatrix::reflectance(double nm) const {
  const std::vector<double>& grid = diagonalNm_;
  const std::vector<double>& r = diagonal_;
  if (grid.empty()) return 0.0;
  if (nm <= grid.front()) return r.front();
  if (nm >= grid.back()) return r.back();
  size_t k = static_cast<size_t>(std::upper_bound(grid.begin(), grid.end(), nm) - grid.begin()) - 1;
  return lerp(r[k], r[k + 1], (nm - grid[k]) / (grid[k + 1] - grid[k]));
}

double ReradiationMatrix::offDiagonal(double o, double i) const {
  if (o <= i) return 0.0;
  if (o < emission_.front() - 1e-9 || o > emission_.back() + 1e-9) return 0.0;
  if (i < excitation_.front() - 1e-9 || i > excitation_.back() + 1e-9) return 0.0;
  size_t ko, ki;
  double to, ti;
  locate(emission_, emissionStep_, o, ko, to);
  locate(excitation_, excitationStep_, i, ki, ti);
  // Corners on or above the diagonal hold reflectance or nothing: they count as 0.
  auto at = [&](size_t a, size_t b) {
    return emission_[a] > excitation_[b] + 1e-9 ? values_[a][b] : 0.0;
  };
  size_t ko1 = std::min(ko + 1, emission_.size() - 1),
         ki1 = std::min(ki + 1, excitation_.size() - 1);
  return lerp(lerp(at(ko, ki), at(ko, ki1), ti), lerp(at(ko1, ki), at(ko1, ki1), ti), to);
}

double ReradiationMatrix::eval(double emissionNm, double excitationNm) const {
  if (std::abs(emissionNm - excitationNm) < 1e-9) return reflectance(emissionNm);
  return offDiagonal(emissionNm, excitationNm) / excitationStep_;
}

double ReradiationMatrix::columnEnergy(size_t column) const {
  double e = 0.0;
  for (size_t o = 0; o < emission_.size(); ++o) e += values_[o][column];
  // Off-diagonal rows are emission bands of width emissionStep per excitation band. The
  // reflectance is what eval() renders there: measured on the diagonal, else (an excitation
  // band outside the emission range) held at the diagonal's end value, which is reflected
  // light all the same.
  const double li = excitation_[column];
  const bool onDiagonal = std::find_if(diagonalNm_.begin(), diagonalNm_.end(), [&](double nm) {
                            return std::abs(nm - li) < 1e-9;
                          }) != diagonalNm_.end();
  const double diag = reflectance(li);
  const double rerad = e - (onDiagonal ? diag : 0.0);
  return diag + rerad * emissionStep_ / excitationStep_;
}

std::optional<size_t> ReradiationMatrix::mostEnergeticColumn() const {
  std::optional<size_t> best;
  for (size_t i = 0; i < excitation_.size(); ++i)
    if (!best || columnEnergy(i) > columnEnergy(*best)) best = i;
  return best;
}

double ReradiationMatrix::quantumYield(size_t column) const {
  const double li = excitation_[column];
  double photons = 0.0;
  for (size_t o = 0; o < emission_.size(); ++o)
    if (emission_[o] > li + 1e-9) photons += values_[o][column] * emission_[o] / li;
  photons *= emissionStep_ / excitationStep_;
  // What is not reflected is absorbed, the held reflectance outside the diagonal included
  // (as columnEnergy counts it).
  double absorbed = 1.0 - reflectance(li);
  return absorbed > 1e-6 ? photons / absorbed : 0.0;
}

bool ReradiationMatrix::excitedBelow(double nm) const {
  for (size_t i = 0; i < excitation_.size() && excitation_[i] < nm; ++i)
    for (size_t o = 0; o < emission_.size(); ++o)
      if (emission_[o] > excitation_[i] + 1e-9 && values_[o][i] > 0.0) return true;
  return false;
}

ReradiationMatrix parseBfc(std::string_view text, const std::string& fileName) {
  return BfcReader(text, fileName).read();
}

ReradiationMatrix loadBfc(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error("reradiation matrix '" + path + "' is a directory, not a BFC file");
  FileText file = readFileText(path);
  if (!file.problem.empty())
    throw Error("cannot read reradiation matrix '" + path + "': " + file.problem);
  return parseBfc(file.text, path);
}

namespace {
const std::map<std::string, ReradiationMatrix>& measuredTable() {
  static std::map<std::string, ReradiationMatrix> table = [] {
    std::map<std::string, ReradiationMatrix> t;
    for (const embedded::File& f : embedded::files()) {
      std::string name = lower(f.name);
      if (name.size() > 4 && name.substr(name.size() - 4) == ".bfc")
        t.emplace(name.substr(0, name.size() - 4), parseBfc(f.content, std::string(f.name)));
    }
    return t;
  }();
  return table;
}
}  // namespace

bool hasMeasuredReradiation(std::string_view name) {
  return measuredTable().count(lower(name)) > 0;
}

const ReradiationMatrix& measuredReradiation(std::string_view name) {
  auto it = measuredTable().find(lower(name));
  if (it == measuredTable().end()) {
    std::string known;
    for (const auto& [n, m] : measuredTable()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown measured reradiation matrix '" + std::string(name) + "' (known: " + known +
                ")");
  }
  return it->second;
}

std::vector<std::string> measuredReradiationNames() {
  std::vector<std::string> out;
  for (const auto& [n, m] : measuredTable()) out.push_back(n);
  return out;
}

}  // namespace prisme
