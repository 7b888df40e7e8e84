// libg3x's snapshot files (docs/libg3x.md §3): `<name>-YYMMDD-HHMM.NN.<ext>`.

#include "illum/io/snapshot.h"

#include <sys/stat.h>

#include <cstdio>
#include <ctime>

#include "illum/io/image_file.h"

namespace illum {

std::string snapshotName(const std::string& name, const std::string& ext) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%y%m%d-%H%M", &tm);
  char file[512];
  for (int n = 0; n < 100; ++n) {
    std::snprintf(file, sizeof file, "%s-%s.%02d.%s", name.c_str(), stamp, n, ext.c_str());
    struct stat st;
    if (stat(file, &st) != 0) return file;
  }
  return file;  // all 100 taken: the last one is overwritten, as libg3x's counter wraps
}

std::string saveSnapshot(const Image8& img, const std::string& name, const std::string& ext) {
  const std::string file = snapshotName(name, ext);
  if (ext == "png")
    writePng(img, file);
  else
    writeJpeg(img, file);
  return file;
}

}  // namespace illum
