// libFuzzer target: the spectrum text format (spectra/README.md) through
// parseSpectrumTable, then column() as a scene would ask for its only column.
#include "fuzz/fuzz_support.h"
#include "spectral/spectrum_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  prisme::fuzz::expectErrorOrSuccess([&] {
    const prisme::SpectrumTable table =
        prisme::parseSpectrumTable(prisme::fuzz::asText(data, size), "fuzz_input.spd");
    if (table.columns.size() == 1) (void)table.column("");
  });
  return 0;
}
