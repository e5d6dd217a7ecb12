// libFuzzer target: BFC bispectral matrices through parseBfc, then the quantities a render
// and `prisme spectrum` compute from the cleaned matrix, so a parse that builds an
// inconsistent matrix shows up where it is used.
#include "fuzz/fuzz_support.h"
#include "spectral/reradiation_matrix.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  prisme::fuzz::expectErrorOrSuccess([&] {
    const prisme::ReradiationMatrix m =
        prisme::parseBfc(prisme::fuzz::asText(data, size), "fuzz_input.BFC");
    for (std::size_t i = 0; i < m.excitation().size(); ++i) {
      (void)m.columnEnergy(i);
      (void)m.quantumYield(i);
    }
    for (double nm = 300.0; nm <= 830.0; nm += 53.0) {
      (void)m.reflectance(nm);
      (void)m.eval(nm + 40.0, nm);
      (void)m.excitedBelow(nm);
    }
  });
  return 0;
}
