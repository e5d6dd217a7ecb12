#pragma once
// Writes that either replace the requested file completely or leave it untouched: the
// data goes to a hidden temporary next to it, and only a successful commit() renames it
// into place. rename() within one directory is atomic on POSIX file systems, so a crash,
// a full disk or an exception half-way through never leaves a truncated image under the
// name the user asked for (which a later run might mistake for a finished render).
#include <filesystem>

namespace prisme {

class AtomicOutput {
 public:
  // Throws prisme::Error when the directory of finalPath does not exist or finalPath is
  // an existing directory (or other non-regular file), so the user sees the path they
  // typed rather than the temporary's name in the error.
  explicit AtomicOutput(std::filesystem::path finalPath);
  // Removes the temporary unless commit() succeeded.
  ~AtomicOutput();

  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  // Where the writer should put the data: ".<name>.tmp-<pid>-<counter>" in the same
  // directory as the final path (same file system, hence an atomic rename).
  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& finalPath() const { return final_; }

  // Renames the temporary onto the final path, replacing any existing file. Throws
  // prisme::Error naming both paths and the OS reason on failure.
  void commit();
  bool committed() const { return committed_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// Throws what AtomicOutput would, and also when no file can be created in the directory
// of finalPath (permissions, read-only file system), naming finalPath and the OS reason.
// Leaves nothing behind. For commands to check every output before the work that
// produces it.
void checkWritable(const std::filesystem::path& finalPath);

}  // namespace prisme
