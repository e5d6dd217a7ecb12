// libFuzzer target: PNG files through readPng8 (any bit depth and colour type to 8-bit
// RGB, text chunks), read from an in-memory file.
//
// readPng8 accepts any header whose decode buffer fits the machine's memory (24 GB here),
// and libFuzzer flags every allocation over -malloc_limit_mb (2 GB): inputs whose IHDR asks
// for more than 256 M pixels are skipped rather than reported. The refusal of headers
// beyond the machine's memory is tested in tests/image/png_io_test.cpp.
#include <map>

#include "fuzz/fuzz_support.h"
#include "image/png_io.h"

namespace {

std::uint32_t bigEndian32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

// The IHDR chunk is the first after the 8-byte signature (libpng refuses anything else):
// length and type take 8 bytes, then width and height.
bool headerWithinFuzzLimit(const std::uint8_t* data, std::size_t size) {
  if (size < 24) return true;
  const std::uint64_t pixels = std::uint64_t{bigEndian32(data + 16)} * bigEndian32(data + 20);
  return pixels <= (std::uint64_t{1} << 28);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!headerWithinFuzzLimit(data, size)) return -1;  // -1: not added to the corpus
  static prisme::fuzz::MemoryFile file("fuzz_input.png");
  const std::string& path = file.hold(data, size);
  prisme::fuzz::expectErrorOrSuccess([&] {
    int w = 0, h = 0;
    std::map<std::string, std::string> text;
    (void)prisme::readPng8(path, w, h, &text);
  });
  return 0;
}
