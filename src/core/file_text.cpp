#include "core/file_text.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace prisme {

FileText readFileText(const std::string& path) {
  FileText out;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    out.problem = std::strerror(errno);
    return out;
  }
  if (S_ISDIR(st.st_mode)) {
    out.problem = "it is a directory";
    return out;
  }
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) {
    out.problem = "it is a device, not a file";
    return out;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.problem = std::strerror(errno);
    return out;
  }
  if (S_ISREG(st.st_mode)) {
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) out.problem = "reading it failed";
    out.text = std::move(text).str();
    return out;
  }
  // A pipe or socket: read in blocks, up to the bound.
  char block[1 << 16];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    out.text.append(block, static_cast<std::size_t>(in.gcount()));
    if (out.text.size() > kMaxStreamedInputBytes) {
      out.text.clear();
      out.problem = "it is not a regular file and gave more than 1 GiB";
      return out;
    }
  }
  if (in.bad()) out.problem = "reading it failed";
  return out;
}

}  // namespace prisme
