#pragma once
// Text files from spectra/ compiled into the binary (see cmake/EmbedFiles.cmake), so
// prisme finds its CIE tables whatever the working directory.
#include <span>
#include <string_view>

namespace prisme::embedded {

struct File {
  std::string_view name;     // file name, e.g. "cie_1931_2deg.csv"
  std::string_view content;  // exact file text
};

std::span<const File> files();

}  // namespace prisme::embedded
