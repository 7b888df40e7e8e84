// Scene files read from disk: the input itself (regular files, pipes, standard input, bounded
// in size) and the mesh and image files it names.

#include "illum/io/scene_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "illum/error.h"
#include "illum/io/image_file.h"
#include "illum/io/mesh_file.h"

namespace illum {

SceneAssets fileAssets() {
  SceneAssets assets;
  assets.mesh = [](const std::string& path) { return loadMesh(path); };
  assets.image = [](const std::string& path) { return loadImageTexture(path); };
  return assets;
}

namespace {
std::string megabytes(std::size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f MiB", static_cast<double>(bytes) / (1 << 20));
  return buf;
}
}  // namespace

std::string readInputFile(const std::string& path, std::size_t maxBytes) {
  const bool stdinput = path == "-";
  const std::string name = stdinput ? "<stdin>" : path;
  const auto tooLarge = [&] {
    return InputError(name + ": larger than the limit of " + megabytes(maxBytes) +
                      " (--max-input-size raises it)");
  };
  int fd = STDIN_FILENO;
  if (!stdinput) {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw InputError(path + ": cannot read file: " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    if (!stdinput) ::close(fd);
    throw InputError(name + ": cannot read file: " + std::strerror(err));
  }
  // Regular files, pipes and standard input only: a device such as /dev/zero never ends.
  if (!stdinput && !S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode)) {
    ::close(fd);
    throw InputError(path + ": not a regular file" +
                     (S_ISDIR(st.st_mode) ? std::string(" (a folder)") : std::string()) +
                     "; expected a scene file, or - for standard input");
  }
  if (!stdinput) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > maxBytes) {
    if (!stdinput) ::close(fd);
    throw tooLarge();
  }
  std::string text;
  std::array<char, 65536> buf;
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      if (!stdinput) ::close(fd);
      throw InputError(name + ": cannot read file: " + std::strerror(err));
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > maxBytes) {
      if (!stdinput) ::close(fd);
      throw tooLarge();
    }
    text.append(buf.data(), static_cast<std::size_t>(n));
  }
  if (!stdinput) ::close(fd);
  return text;
}

Scene loadScene(const std::string& path, std::size_t maxBytes) {
  const std::string text = readInputFile(path, maxBytes);
  const bool stdinput = path == "-";
  std::string baseDir = stdinput ? "." : std::filesystem::path(path).parent_path().string();
  Scene scene =
      parseScene(text, stdinput ? "<stdin>" : path, baseDir.empty() ? "." : baseDir, fileAssets());
  if (!stdinput) scene.sourceFiles.insert(scene.sourceFiles.begin(), path);
  return scene;
}

}  // namespace illum
