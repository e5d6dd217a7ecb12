#pragma once
// The whole text of a file the user named (a scene, OBJ, MTL, spectrum, BFC or pbrt file).
//
// A directory opens on Linux and reads as empty, which would give a baffling parse error; a
// device such as /dev/zero never ends, and reading it would fill memory. Regular files are
// read whole; devices and directories are refused; a pipe or socket (a shell's process
// substitution, `<(generate-scene)`) is read up to kMaxStreamedInputBytes.
#include <cstddef>
#include <string>

namespace prisme {

inline constexpr std::size_t kMaxStreamedInputBytes = std::size_t(1) << 30;  // 1 GiB

struct FileText {
  std::string text;
  // Empty when the file was read; otherwise why not, as a clause: "it is a directory",
  // "No such file or directory", ...
  std::string problem;
};

FileText readFileText(const std::string& path);

}  // namespace prisme
