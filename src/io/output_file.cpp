// Output files that appear complete or not at all (include/illum/io/output_file.h).
//
// Linux: open(folder, O_TMPFILE) gives a file with no name; once every byte is written it is
// linked to the target name (linkat through /proc/self/fd, or AT_EMPTY_PATH), directly when
// the target does not exist, otherwise to a temporary name that is renamed over the target
// (rename is atomic). Killed at any moment, the process leaves either the old file or the new
// one, and at most a temporary name for the few microseconds between linkat and rename.
// Elsewhere (file systems without O_TMPFILE), the bytes go to `target.tmp-XXXXXX`, which a
// signal handler removes through discardUnfinishedOutputs().

#include "illum/io/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "illum/error.h"

namespace illum {
namespace {

// Temporary names of outputs being written, for discardUnfinishedOutputs() (a signal handler
// may read them at any moment: fixed storage, lock-free atomics, no allocation).
constexpr int kSlots = 32;
constexpr std::size_t kNameMax = 4096;
char gNames[kSlots][kNameMax];
std::atomic<int> gSlotState[kSlots];  // 0 free, 1 being filled, 2 holds a name to remove

int registerName(const std::string& name) {
  if (name.size() >= kNameMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (gSlotState[i].compare_exchange_strong(expected, 1)) {
      std::memcpy(gNames[i], name.c_str(), name.size() + 1);
      gSlotState[i].store(2);
      return i;
    }
  }
  return -1;  // more than kSlots outputs at once: this one is simply not cleaned by a signal
}

void unregisterName(int slot) {
  if (slot >= 0) gSlotState[slot].store(0);
}

[[noreturn]] void fail(const std::string& path, const char* what, int err) {
  throw InputError(path + ": " + what + ": " + std::strerror(err));
}

std::string folderOf(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

// Gives the anonymous file `fd` the name `name`; 0 or an errno value.
int linkAnonymous(int fd, const std::string& name) {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) return 0;
  const int err = errno;
  if (err != ENOENT || ::access("/proc/self/fd", F_OK) == 0) return err;
  // No /proc: AT_EMPTY_PATH links the descriptor itself (needs CAP_DAC_READ_SEARCH).
  return ::linkat(fd, "", AT_FDCWD, name.c_str(), AT_EMPTY_PATH) == 0 ? 0 : errno;
}

std::atomic<unsigned> gCounter{0};

}  // namespace

OutputFile::OutputFile(const std::string& path) : path_(path) {
  if (path.empty()) throw InputError("the output file name is empty");
  if (path == "-") {
    fd_ = STDOUT_FILENO;
    direct_ = true;
    return;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": cannot write file: it is a folder");
    if (!S_ISREG(st.st_mode)) {
      // A FIFO, a terminal, /dev/null: write into it (nothing to replace atomically).
      fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd_ < 0) fail(path, "cannot write file", errno);
      direct_ = true;
      return;
    }
    // A symbolic link to a file: replace the file it points to, not the link.
    struct stat lst {};
    if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) {
      char resolved[PATH_MAX];
      if (::realpath(path.c_str(), resolved)) path_ = resolved;
    }
  }
  const std::string folder = folderOf(path_);
  fd_ = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd_ >= 0) {
    anonymous_ = true;
    return;
  }
  const int err = errno;
  if (err != EOPNOTSUPP && err != EISDIR && err != EINVAL && err != ENOSYS)
    fail(path, "cannot write file", err);
  // No O_TMPFILE here: a temporary name beside the target.
  std::string tmpl = path_ + ".tmp-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  fd_ = ::mkostemp(buf.data(), O_CLOEXEC);
  if (fd_ < 0) fail(path, "cannot write file", errno);
  tmpName_ = buf.data();
  slot_ = registerName(tmpName_);
  ::fchmod(fd_, 0644);
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::discard() {
  if (fd_ >= 0 && fd_ != STDOUT_FILENO) ::close(fd_);
  fd_ = -1;
  if (!tmpName_.empty() && !committed_) ::unlink(tmpName_.c_str());
  unregisterName(slot_);
  slot_ = -1;
  tmpName_.clear();
}

void OutputFile::write(const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd_, p, n);
    if (k < 0) {
      if (errno == EINTR) continue;
      fail(path_, "cannot write file", errno);
    }
    p += k;
    n -= static_cast<std::size_t>(k);
  }
}

void OutputFile::commit() {
  if (direct_) {
    committed_ = true;
    if (fd_ != STDOUT_FILENO && ::close(fd_) != 0) {
      fd_ = -1;
      fail(path_, "cannot write file", errno);
    }
    fd_ = -1;
    return;
  }
  if (anonymous_) {
    int err = linkAnonymous(fd_, path_);
    if (err == EEXIST) {
      // Replace the old file: link under a temporary name, then rename over it.
      tmpName_ = path_ + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(gCounter++);
      slot_ = registerName(tmpName_);
      err = linkAnonymous(fd_, tmpName_);
      if (err == 0 && ::rename(tmpName_.c_str(), path_.c_str()) != 0) err = errno;
    }
    if (err != 0) {
      discard();
      fail(path_, "cannot write file", err);
    }
    committed_ = true;
    ::close(fd_);
    fd_ = -1;
    unregisterName(slot_);
    slot_ = -1;
    tmpName_.clear();
    return;
  }
  // The temporary-name fallback.
  if (::close(fd_) != 0) {
    fd_ = -1;
    const int err = errno;
    discard();
    fail(path_, "cannot write file", err);
  }
  fd_ = -1;
  if (::rename(tmpName_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    discard();
    fail(path_, "cannot write file", err);
  }
  committed_ = true;
  unregisterName(slot_);
  slot_ = -1;
  tmpName_.clear();
}

void discardUnfinishedOutputs() {
  for (int i = 0; i < kSlots; ++i)
    if (gSlotState[i].load() == 2) ::unlink(gNames[i]);
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace illum
