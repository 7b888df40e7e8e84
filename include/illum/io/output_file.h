#pragma once
// Output files that are never half-written: the bytes go to a file without a name (Linux
// O_TMPFILE in the target's folder) that is linked into place only when complete, or, where
// the file system cannot do that, to a temporary name beside the target that is renamed over
// it. A failed or interrupted write leaves the old file as it was. docs/reliability.md.

#include <cstddef>
#include <string>

namespace illum {

/// A file being written to `path`; invisible until commit(). Throws InputError (with the path
/// and the system's reason) when the folder cannot hold it or a write fails (disk full,
/// RLIMIT_FSIZE, read-only folder). An existing target that is not a regular file (a FIFO, a
/// terminal, /dev/null) is written directly, and "-" means standard output.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();  ///< discards the bytes unless commit() succeeded
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends n bytes; throws InputError on failure.
  void write(const void* data, std::size_t n);
  /// Makes the complete file visible at the path (replacing an older one); throws InputError.
  void commit();

 private:
  std::string path_;
  int fd_ = -1;
  bool direct_ = false;     ///< writing straight into a non-regular target (or stdout)
  bool anonymous_ = false;  ///< O_TMPFILE: no name until commit
  std::string tmpName_;     ///< the temporary name (rename fallback), registered for cleanup
  int slot_ = -1;           ///< cleanup registry slot of tmpName_
  bool committed_ = false;
  void discard();
};

/// Removes the temporary files of outputs still being written. Async-signal-safe: a signal
/// handler calls it before _exit so that an interrupted run leaves no file behind.
void discardUnfinishedOutputs();

/// Whether two paths name the same existing file (same device and inode, through links).
bool sameFile(const std::string& a, const std::string& b);

}  // namespace illum
