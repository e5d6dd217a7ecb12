// libFuzzer target: pbrt-v4 scene text through the importer (tokenizer, directives, graphics
// state, parameter lists, materials, textures, shapes, lights) and the converted document
// through parseScene, as `prisme render scene.pbrt` reads it. Files the text names resolve
// against scenes/pbrt/, so the seed scene finds its textures.
#include "fuzz/fuzz_support.h"
#include "scene/pbrt/pbrt_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  prisme::fuzz::expectErrorOrSuccess([&] {
    const std::string name = PRISME_SOURCE_DIR "/scenes/pbrt/fuzz_input.pbrt";
    prisme::pbrt::Conversion c = prisme::pbrt::convertText(
        std::string(prisme::fuzz::asText(data, size)), name, name + ".json");
    prisme::pbrt::parseConverted(c, name + ".json");
  });
  return 0;
}
