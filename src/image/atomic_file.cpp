#include "image/atomic_file.h"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <string>
#include <utility>

#include "core/error.h"
#include "image/temp_registry.h"

namespace fs = std::filesystem;

namespace prisme {

namespace {

std::function<int(const fs::path&)> gWriteFault;

[[noreturn]] void fail(const fs::path& finalPath, const std::string& why) {
  throw Error("cannot write '" + finalPath.string() + "': " + why);
}

std::string directoryName(const fs::path& dir) {
  return dir.empty() ? std::string("the current directory") : "directory '" + dir.string() + "'";
}

// What the final path resolves to: the file to replace (symlinks followed, as cp does)
// and whether it is a special file to write in place.
struct Target {
  fs::path path;
  bool special = false;  // character device or FIFO
  bool exists = false;
  mode_t mode = 0;
};

Target resolve(const fs::path& finalPath) {
  if (finalPath.empty()) throw Error("cannot write file: the output path is empty");
  if (!finalPath.has_filename()) fail(finalPath, "the path names a directory");
  Target t{finalPath};
  // A device or pipe reached through links is opened by the name given: /dev/stdout links
  // to /proc/self/fd/1, which for a pipe links to "pipe:[N]", no path at all, yet opening
  // the link reaches the pipe.
  struct stat followed {};
  if (::stat(finalPath.c_str(), &followed) == 0 &&
      (S_ISCHR(followed.st_mode) || S_ISFIFO(followed.st_mode))) {
    t.special = t.exists = true;
    return t;
  }
  // Follow a chain of symlinks by hand so a dangling one names the file to create; 40 is
  // Linux's own limit (MAXSYMLINKS).
  struct stat st {};
  for (int hops = 0;; ++hops) {
    if (::lstat(t.path.c_str(), &st) != 0) break;
    if (!S_ISLNK(st.st_mode)) {
      t.exists = true;
      break;
    }
    if (hops == 40) fail(finalPath, "too many levels of symbolic links");
    std::error_code ec;
    const fs::path link = fs::read_symlink(t.path, ec);
    if (ec) fail(finalPath, "cannot read the symbolic link: " + ec.message());
    t.path = link.is_absolute() ? link : t.path.parent_path() / link;
  }
  if (t.exists) {
    if (S_ISDIR(st.st_mode)) fail(finalPath, "it is an existing directory");
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      t.special = true;
      return t;
    }
    if (!S_ISREG(st.st_mode)) fail(finalPath, "it exists and is not a regular file or device");
    t.mode = st.st_mode & 07777;
  }
  if (!t.path.has_filename()) fail(finalPath, "the path names a directory");
  const fs::path dir = t.path.parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::is_directory(dir, ec)) {
    // Built piecewise: `"'" + std::string` trips GCC 12's false -Wrestrict (PR 105329).
    std::string why = fs::exists(dir, ec) ? "'" : "directory '";
    why += dir.string();
    why += fs::exists(dir, ec) ? "' is not a directory" : "' does not exist";
    fail(finalPath, why);
  }
  // Refused here, before a render, not when the finished file is renamed into place.
  const long nameMax = ::pathconf(dir.empty() ? "." : dir.c_str(), _PC_NAME_MAX);
  const std::size_t name = t.path.filename().string().size();
  if (name > static_cast<std::size_t>(nameMax > 0 ? nameMax : 255))
    fail(finalPath, "the file name is " + std::to_string(name) + " bytes long, more than the " +
                        std::to_string(nameMax > 0 ? nameMax : 255) + " its file system allows");
  if (t.path.string().size() >= PATH_MAX)
    fail(finalPath, "the path is " + std::to_string(t.path.string().size()) +
                        " bytes long; the system's limit is " + std::to_string(PATH_MAX - 1));
  return t;
}

// ".prisme-" + 10 characters from a 62-letter alphabet (about 60 bits from getrandom)
// + ".tmp": unpredictable, and 22 bytes whatever the final name's length.
std::string randomTemporaryName() {
  static const char kAlphabet[] = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz";
  unsigned char bytes[10];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(std::string("cannot draw a temporary name: ") + std::strerror(errno));
    got += static_cast<std::size_t>(n);
  }
  std::string name = ".prisme-";
  for (unsigned char b : bytes) name += kAlphabet[b % 62];
  name += ".tmp";
  return name;
}

}  // namespace

void setWriteFaultForTesting(std::function<int(const fs::path&)> fault) {
  gWriteFault = std::move(fault);
}

AtomicOutput::AtomicOutput(fs::path finalPath) : final_(std::move(finalPath)) {
  Target t = resolve(final_);
  target_ = t.path;
  if (t.special) {
    // Written in place: renaming over /dev/null would replace the device with a file.
    direct_ = true;
    temp_ = target_;
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd_ < 0) fail(final_, std::strerror(errno));
    // A pipe cannot seek, and an EXR writer goes back to fill in its offset table: the
    // file is then made in memory and sent whole by finish(), so the reader gets a complete
    // file or, when the work fails, nothing.
    buffered_ = ::lseek(fd_, 0, SEEK_CUR) < 0 && errno == ESPIPE;
    return;
  }
  const fs::path dir = target_.parent_path();
  for (int attempt = 0;; ++attempt) {
    temp_ = dir / randomTemporaryName();
    // Registered before it exists, so a second Ctrl-C can never miss a file it created.
    registrySlot_ = registerTemporary(temp_.c_str());
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) break;
    const int err = errno;
    unregisterTemporary(registrySlot_);
    registrySlot_ = -1;
    if (err == EEXIST && attempt < 100) continue;
    fail(final_, "cannot create files in " + directoryName(dir) + ": " + std::strerror(err));
  }
  // The kernel applied the umask to 0666; a file being replaced keeps its own bits.
  if (t.exists) ::fchmod(fd_, t.mode);
}

AtomicOutput::~AtomicOutput() {
  closeQuietly();
  if (!published_ && !direct_) ::unlink(temp_.c_str());
  unregisterTemporary(registrySlot_);
}

void AtomicOutput::closeQuietly() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void AtomicOutput::write(const void* data, std::size_t n) {
  const auto failWrite = [&](const std::string& why) {
    if (error_.empty()) error_ = why;
    fail(final_, why);
  };
  if (fd_ < 0) failWrite("write after the file was closed");
  if (gWriteFault)
    if (int err = gWriteFault(final_)) failWrite(std::strerror(err));
  const char* p = static_cast<const char*>(data);
  if (buffered_) {
    if (buffer_.size() < position_ + n) buffer_.resize(position_ + n);
    std::copy(p, p + n, buffer_.begin() + static_cast<std::ptrdiff_t>(position_));
    position_ += n;
    return;
  }
  writeAll(p, n, failWrite);
}

void AtomicOutput::writeAll(const char* p, std::size_t n,
                            const std::function<void(const std::string&)>& failWrite) {
  while (n > 0) {
    ssize_t w = ::write(fd_, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) failWrite(std::strerror(errno));
    if (w == 0) failWrite("the device accepted no data");
    p += w;
    n -= static_cast<std::size_t>(w);
    position_ += static_cast<std::uint64_t>(w);
  }
}

void AtomicOutput::seek(std::uint64_t position) {
  if (position == position_) return;
  if (buffered_) {
    position_ = position;
    return;
  }
  if (::lseek(fd_, static_cast<off_t>(position), SEEK_SET) < 0) {
    error_ = std::string("cannot seek (a pipe cannot take this format): ") + std::strerror(errno);
    fail(final_, error_);
  }
  position_ = position;
}

void AtomicOutput::finish() {
  if (finished_) return;
  if (!error_.empty()) fail(final_, error_);
  if (buffered_) {
    const std::uint64_t end = position_;
    writeAll(buffer_.data(), buffer_.size(), [&](const std::string& why) {
      if (error_.empty()) error_ = why;
      fail(final_, why);
    });
    position_ = end;
    std::vector<char>().swap(buffer_);
  }
  // A device or pipe has nothing to make durable (fsync on them fails with EINVAL).
  if (!direct_ && ::fsync(fd_) != 0) fail(final_, std::strerror(errno));
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) fail(final_, std::strerror(errno));
  finished_ = true;
}

void AtomicOutput::publish() {
  if (published_) return;
  if (!finished_) fail(final_, "published before it was finished");
  if (!direct_) {
    if (::rename(temp_.c_str(), target_.c_str()) != 0) {
      fail(final_,
           "renaming the temporary '" + temp_.string() + "' failed: " + std::strerror(errno));
    }
    // The rename is durable only once the directory entry is on disk.
    const fs::path dir = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
    int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
      const bool synced = ::fsync(dfd) == 0 || errno == EINVAL;
      const int err = errno;
      ::close(dfd);
      published_ = true;
      if (!synced)
        fail(final_,
             "written, but syncing " + directoryName(dir) + " failed: " + std::strerror(err));
    }
  }
  published_ = true;
}

void AtomicOutput::commit() {
  finish();
  publish();
}

void checkWritable(const fs::path& finalPath) {
  Target t = resolve(finalPath);
  if (t.special) {
    // Opening a FIFO would wait for a reader: ask for permission only.
    if (::access(t.path.c_str(), W_OK) != 0) fail(finalPath, std::strerror(errno));
    return;
  }
  // Creating the temporary the real write would create is the one test that covers
  // permissions, read-only mounts and ACLs alike; the destructor removes it again.
  AtomicOutput probe(finalPath);
}

}  // namespace prisme
