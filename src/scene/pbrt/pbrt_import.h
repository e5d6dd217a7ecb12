#pragma once
// pbrt-v4 scene files (pbrt.org/fileformat-v4) translated into prisme's JSON scene document,
// which the scene loader then reads like any other: every check the loader makes applies to
// an imported scene too, and `prisme convert` writes exactly the text `prisme render` reads.
// What prisme cannot represent is reported once per directive or parameter, located, and
// skipped; with `strict` any such report refuses the conversion.
#include <string>
#include <vector>

#include "scene/scene_description.h"

namespace prisme::pbrt {

struct ConvertOptions {
  bool strict = false;
};

struct Conversion {
  std::string json;
  std::vector<std::string> warnings;  // what was skipped or approximated, located
  std::vector<std::string> notes;     // what was ignored on purpose (an output file name)
};

// `jsonPath` is where the document will live: file names in it are relative to its directory.
Conversion convertFile(const std::string& pbrtPath, const std::string& jsonPath,
                       const ConvertOptions& options = {});
Conversion convertText(std::string text, const std::string& fileName, const std::string& jsonPath,
                       const ConvertOptions& options = {});

// Converts in memory and loads the result. The conversion's warnings and notes, already
// located and labelled, go to `messages`; the loader's own stay in the scene's warnings.
SceneDescription loadScene(const std::string& pbrtPath, std::vector<std::string>& messages,
                           const ConvertOptions& options = {});
// Loads a conversion's document as if it lived at `jsonName`; a loader error is located at
// the pbrt directive the offending JSON line came from.
SceneDescription parseConverted(const Conversion& c, const std::string& jsonName);

bool isPbrtPath(const std::string& path);

}  // namespace prisme::pbrt
