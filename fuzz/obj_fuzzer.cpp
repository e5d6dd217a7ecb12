// libFuzzer target: Wavefront OBJ text through parseObj (the validating pre-pass,
// tinyobjloader, triangulation, de-indexing and normal repair).
#include "fuzz/fuzz_support.h"
#include "geometry/obj_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  prisme::fuzz::expectErrorOrSuccess(
      [&] { prisme::parseObj(std::string(prisme::fuzz::asText(data, size)), "fuzz_input.obj"); });
  return 0;
}
