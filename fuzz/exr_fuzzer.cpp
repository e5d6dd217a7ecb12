// libFuzzer target: OpenEXR files through readExr (header, channel sorting, float and
// UINT slices, string attributes), read from an in-memory file.
//
// readExr accepts any image whose buffers fit the machine's memory (24 GB here), and
// libFuzzer flags every allocation over -malloc_limit_mb (2 GB): OpenEXR's own header
// limit (Imf::Header::setMaxImageSize, made for this) keeps the fuzzed images below it, so
// the time goes to the decoder instead of to headers that are only large. The refusal of
// data windows beyond the machine's memory is tested in tests/image/exr_io_test.cpp.
#include <OpenEXR/ImfHeader.h>

#include "fuzz/fuzz_support.h"
#include "image/exr_io.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Imf::Header::setMaxImageSize(2048, 2048);
  Imf::Header::setMaxTileSize(2048, 2048);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static prisme::fuzz::MemoryFile file("fuzz_input.exr");
  const std::string& path = file.hold(data, size);
  prisme::fuzz::expectErrorOrSuccess([&] { (void)prisme::readExr(path); });
  return 0;
}
