#pragma once
// Checks on the files a command will write, made before any work: the kind of image
// follows the extension (as in pbrt-v4 and Mitsuba 3), no two outputs share a name, no
// output overwrites an input, and every output's directory exists and takes new files.
#include <string>
#include <string_view>
#include <vector>

namespace prisme::app {

enum class ImageKind { Exr, Png };

// The kind named by the extension of `path` (".exr" or ".png", any case). Throws
// prisme::Error naming `option`, the path and the extensions in `accepted` otherwise.
ImageKind imageKind(const std::string& path, std::string_view option,
                    const std::vector<ImageKind>& accepted);

// Throws prisme::Error unless `path` can be written (image/atomic_file.h: checkWritable)
// and is none of `inputs` (compared as files, so "./a.png" and "a.png" are the same).
void checkOutputFile(const std::string& path, std::string_view option,
                     const std::vector<std::string>& inputs = {});

// Throws prisme::Error unless `dir` is an existing directory, or can be created, and new
// files can be made in it (or in the nearest existing directory above it).
void checkOutputDirectory(const std::string& dir, std::string_view option);

// Where `prisme render` writes. -o PATH.exr: the EXR, and its display PNG beside it
// (PATH.png, or --png) unless --no-png; -o PATH.png: only the display PNG, for which the
// EXR-only options are refused. Without -o: <scene name>.exr in the current directory.
struct RenderPaths {
  std::string exr;  // empty: no EXR
  std::string png;  // empty: no PNG
};
struct RenderPathRequest {
  std::string scene;
  std::string output;  // -o, may be empty
  std::string png;     // --png, may be empty
  bool noPng = false;
  std::vector<std::string> exrOnlyOptions;  // the EXR-only options given, e.g. "--xyz"
};
// Resolves and checks the paths (checkOutputFile on each). Throws prisme::Error.
RenderPaths planRenderPaths(const RenderPathRequest& request);

}  // namespace prisme::app
