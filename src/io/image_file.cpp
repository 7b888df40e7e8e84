// Image files: PNG and JPEG output written atomically (illum/io/output_file.h). Reading them:
// image_read.cpp.

#include "illum/io/image_file.h"

#include <stb_image_write.h>

#include <string>

#include "illum/error.h"
#include "illum/io/output_file.h"
#include "illum/io/png_writer.h"

namespace illum {
namespace {
// stb_image_write's callback: appends to a string.
void appendCallback(void* ctx, void* data, int size) {
  static_cast<std::string*>(ctx)->append(static_cast<const char*>(data),
                                         static_cast<std::size_t>(size));
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  OutputFile out(path);
  out.write(bytes.data(), bytes.size());
  out.commit();
}

void writePng(const Image8& img, const std::string& path) {
  writeFileAtomically(path, encodePng(img.rgb.data(), img.width, img.height));
}

void writeJpeg(const Image8& img, const std::string& path, int quality) {
  std::string bytes;
  if (!stbi_write_jpg_to_func(appendCallback, &bytes, img.width, img.height, 3, img.rgb.data(),
                              quality))
    throw InputError(path + ": cannot write file: JPEG encoding failed");
  writeFileAtomically(path, bytes);
}

}  // namespace illum
