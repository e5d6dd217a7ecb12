#include "app/output_paths.h"

#include <unistd.h>
#include <climits>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "image/atomic_file.h"

namespace fs = std::filesystem;

namespace prisme::app {
namespace {

const char* extensionOf(ImageKind k) {
  return k == ImageKind::Exr ? ".exr" : ".png";
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::absolute(a, ec).lexically_normal() == fs::absolute(b, ec).lexically_normal();
}

// A character device or FIFO (after symlinks): /dev/null, /dev/stdout, a named pipe.
bool isSpecialFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  return !ec && (fs::is_character_file(st) || fs::is_fifo(st));
}

}  // namespace

ImageKind imageKind(const std::string& path, std::string_view option,
                    const std::vector<ImageKind>& accepted) {
  std::string ext = lower(fs::path(path).extension().string());
  for (ImageKind k : accepted)
    if (ext == extensionOf(k)) return k;
  std::string list;
  for (size_t i = 0; i < accepted.size(); ++i)
    list += std::string(i == 0                     ? ""
                        : i + 1 == accepted.size() ? " or "
                                                   : ", ") +
            extensionOf(accepted[i]);
  throw UsageError(
      "prisme: error: " + std::string(option) + " '" + path + "': " +
      (ext.empty() ? std::string("no file extension") : "unknown image extension '" + ext + "'") +
      "; the image kind follows the extension: use " + list);
}

void checkOutputFile(const std::string& path, std::string_view option,
                     const std::vector<std::string>& inputs) {
  for (const std::string& in : inputs)
    if (sameFile(path, in))
      throw Error("prisme: error: " + std::string(option) + " '" + path +
                  "' would overwrite the input '" + in + "'");
  try {
    checkWritable(path);
  } catch (const Error& e) {
    throw Error("prisme: error: " + std::string(option) + ": " + e.what());
  }
}

void checkOutputDirectory(const std::string& dir, std::string_view option) {
  auto fail = [&](const std::string& why) {
    throw Error("prisme: error: " + std::string(option) + " '" + dir + "': " + why);
  };
  if (dir.empty()) fail("the directory name is empty");
  std::error_code ec;
  fs::path existing = dir;
  while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
  if (existing.empty()) existing = ".";
  if (!fs::is_directory(existing, ec)) {
    fail(existing == fs::path(dir) ? "it exists and is not a directory"
                                   : "'" + existing.string() + "' is not a directory");
  }
  // A name too long for the file system would fail only when the first file is written,
  // after the render.
  const long nameMax = ::pathconf(existing.c_str(), _PC_NAME_MAX);
  for (const fs::path& part : fs::path(dir))
    if (part.string().size() > static_cast<std::size_t>(nameMax > 0 ? nameMax : 255))
      fail("the name '" + part.string().substr(0, 16) + "...' is " +
           std::to_string(part.string().size()) + " bytes long, more than the " +
           std::to_string(nameMax > 0 ? nameMax : 255) + " its file system allows");
  if (fs::absolute(dir, ec).string().size() + 64 >= PATH_MAX)
    fail("the path is " + std::to_string(fs::absolute(dir, ec).string().size()) +
         " bytes long, too close to the system's limit of " + std::to_string(PATH_MAX - 1) +
         " for the files made in it");
  // access() also reports a read-only file system (EROFS).
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    const int err = errno;
    fail("cannot create files in '" + existing.string() + "': " + std::strerror(err));
  }
}

RenderPaths planRenderPaths(const RenderPathRequest& r) {
  RenderPaths p;
  if (r.output.empty()) {
    p.exr = fs::path(r.scene).stem().string() + ".exr";
  } else if (isSpecialFile(r.output) && lower(fs::path(r.output).extension().string()) != ".png") {
    // A device or pipe has no extension to follow: it gets the EXR (and no PNG "beside"
    // it unless --png names one), so `-o /dev/null` renders and discards honestly.
    p.exr = r.output;
  } else if (imageKind(r.output, "-o", {ImageKind::Exr, ImageKind::Png}) == ImageKind::Exr) {
    p.exr = r.output;
  }
  if (p.exr.empty()) {
    // -o PATH.png: a display image only.
    auto refuse = [&](const std::string& what) {
      throw UsageError("prisme: error: -o '" + r.output + "' writes only a display PNG; " + what +
                       " (use -o NAME.exr for a linear EXR)");
    };
    if (!r.png.empty()) refuse("--png names the PNG beside an EXR and cannot be combined");
    if (r.noPng) refuse("with --no-png there is nothing to write");
    if (!r.exrOnlyOptions.empty()) {
      std::string list;
      for (const std::string& opt : r.exrOnlyOptions) list += (list.empty() ? "" : ", ") + opt;
      refuse(list + (r.exrOnlyOptions.size() > 1 ? " apply" : " applies") + " to the EXR only");
    }
    p.png = r.output;
  } else if (!r.noPng && !(r.png.empty() && isSpecialFile(p.exr))) {
    p.png = r.png.empty() ? fs::path(p.exr).replace_extension(".png").string() : r.png;
    if (!r.png.empty() && !isSpecialFile(r.png)) imageKind(r.png, "--png", {ImageKind::Png});
  }
  const char* exrOption = r.output.empty() ? "output" : "-o";
  const char* pngOption = !r.png.empty() ? "--png" : exrOption;
  if (!p.exr.empty()) checkOutputFile(p.exr, exrOption, {r.scene});
  if (!p.png.empty()) checkOutputFile(p.png, pngOption, {r.scene});
  if (!p.exr.empty() && !p.png.empty() && sameFile(p.exr, p.png))
    throw UsageError("prisme: error: the EXR and the PNG would both be '" + p.png + "'");
  return p;
}

}  // namespace prisme::app
