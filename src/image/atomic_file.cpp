#include "image/atomic_file.h"

#include <unistd.h>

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
    throw Error("cannot write '" + final_.string() + "': directory '" + dir.string() +
                "' does not exist");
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
