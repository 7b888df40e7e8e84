// Regular input files only (input_file.h).

#include "input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "illum/error.h"

namespace illum {

std::FILE* openRegularFile(const std::string& path, const char* what, std::uint64_t& size) {
  const std::string prefix = path + ": " + what + ": ";
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw InputError(prefix + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(prefix + "is a directory");
  if (!S_ISREG(st.st_mode)) throw InputError(prefix + "not a regular file");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(prefix + std::strerror(errno));
  size = static_cast<std::uint64_t>(st.st_size);
  return f;
}

}  // namespace illum
