// libFuzzer target: OpenEXR files through readExr (header, channel sorting, float and
// UINT slices, string attributes), read from an in-memory file.
//
// readExr accepts any image whose buffers fit the machine's memory (24 GB here), and
// libFuzzer flags every allocation over -malloc_limit_mb (2 GB): OpenEXR's own header limit
// (Imf::Header::setMaxImageSize, made for this) keeps fuzzed images at 64x64 (the seeds are
// 16x16), so the time goes to the decoder rather than to filling large planes that are only
// declared. The refusal of data windows beyond the machine's memory is tested in
// tests/image/exr_io_test.cpp.
#include <OpenEXR/ImfHeader.h>

#include "fuzz/fuzz_support.h"
#include "image/exr_io.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Imf::Header::setMaxImageSize(64, 64);
  Imf::Header::setMaxTileSize(64, 64);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static prisme::fuzz::MemoryFile file("fuzz_input.exr");
  const std::string& path = file.hold(data, size);
  prisme::fuzz::expectErrorOrSuccess([&] { (void)prisme::readExr(path); });
  return 0;
}
