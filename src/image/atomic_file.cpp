#include "image/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <atomic>
#include <string>
#include <system_error>
#include <utility>

#include "core/error.h"

namespace prisme {

namespace {

// Distinguishes temporaries of concurrent writers within one process (e.g. an EXR and
// a PNG of the same render written from different threads); the pid separates processes.
std::atomic<unsigned> gTempCounter{0};

}  // namespace

AtomicOutput::AtomicOutput(std::filesystem::path finalPath) : final_(std::move(finalPath)) {
  if (final_.empty()) throw Error("cannot write file: the output path is empty");
  if (!final_.has_filename()) {
    throw Error("cannot write '" + final_.string() + "': the path names a directory");
  }
  const std::filesystem::path dir = final_.parent_path();
  std::error_code ec;
  if (!dir.empty() && !std::filesystem::is_directory(dir, ec)) {
    throw Error("cannot write '" + final_.string() + "': " +
                (std::filesystem::exists(dir, ec)
                     ? "'" + dir.string() + "' is not a directory"
                     : "directory '" + dir.string() + "' does not exist"));
  }
  // rename() would fail on a directory only at commit(), after all the work; and on a
  // device or FIFO it would replace the node itself.
  const std::filesystem::file_status st = std::filesystem::status(final_, ec);
  if (std::filesystem::is_directory(st)) {
    throw Error("cannot write '" + final_.string() + "': it is an existing directory");
  }
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    throw Error("cannot write '" + final_.string() + "': it exists and is not a regular file");
  }
  // Appended piecewise: `"." + std::string` trips GCC 12's false -Wrestrict (PR 105329).
  std::string name = ".";
  name += final_.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(gTempCounter.fetch_add(1));
  temp_ = dir / name;
}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  // Best effort: the writer may never have created the file, and a destructor must not
  // throw while an exception from the failed write is propagating.
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
}

void checkWritable(const std::filesystem::path& finalPath) {
  AtomicOutput probe(finalPath);
  // Creating the temporary the real write would create is the one test that covers
  // permissions, read-only mounts and ACLs alike; the destructor removes it again.
  int fd = ::open(probe.tempPath().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int err = errno;
    const std::filesystem::path dir = finalPath.parent_path();
    throw Error(
        "cannot write '" + finalPath.string() + "': cannot create files in " +
        (dir.empty() ? std::string("the current directory") : "directory '" + dir.string() + "'") +
        ": " + std::strerror(err));
  }
  ::close(fd);
}

void AtomicOutput::commit() {
  if (committed_) return;
  std::error_code ec;
  std::filesystem::rename(temp_, final_, ec);
  if (ec) {
    throw Error("cannot write '" + final_.string() + "': renaming the temporary '" +
                temp_.string() + "' failed: " + ec.message());
  }
  committed_ = true;
}

}  // namespace prisme
