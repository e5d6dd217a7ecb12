// libFuzzer target: scene JSON through parseScene, the whole located-error parser (JSON,
// materials, shapes, spectra, transforms). Relative references resolve against
// scenes/<dir>/, so seeds from the scene folders find the meshes and spectra they name.
#include "fuzz/fuzz_support.h"
#include "scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  prisme::fuzz::expectErrorOrSuccess([&] {
    prisme::parseScene(std::string(prisme::fuzz::asText(data, size)),
                       PRISME_SOURCE_DIR "/scenes/tests/fuzz_input.json");
  });
  return 0;
}
