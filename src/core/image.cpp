// Image conversion and PNG output (stb_image_write), written atomically.

#include "illum/image.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <stb_image.h>
#include <stb_image_write.h>

#include "illum/error.h"
#include "png_writer.h"

namespace illum {

std::uint8_t toByte(float v) {
  // Clamp to [0,1] (SPEC §2), then round to the nearest 8-bit value (SPEC §7).
  if (!(v > 0.0f)) return 0;  // also maps NaN to 0
  if (v >= 1.0f) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0f));
}

namespace {
float srgbEncode(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

struct PngSink {  // an stb write callback target that remembers failures
  std::FILE* file;
  bool failed = false;
};

void writeCallback(void* ctx, void* data, int size) {
  PngSink* sink = static_cast<PngSink*>(ctx);
  const std::size_t n = static_cast<std::size_t>(size);
  if (std::fwrite(data, 1, n, sink->file) != n) sink->failed = true;
}
}  // namespace

Image8 to8bit(const Image& img, bool srgb) {
  Image8 out;
  out.width = img.width;
  out.height = img.height;
  out.rgb.resize(img.pixels.size() * 3);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    const glm::vec3 c = img.pixels[i];
    for (int k = 0; k < 3; ++k)
      out.rgb[i * 3 + k] = toByte(srgb ? srgbEncode(c[k]) : c[k]);
  }
  return out;
}

namespace {
// Writes through `encode` into a temporary file beside `path`, then renames it: a reader never
// sees half an image and a failure leaves an older file at `path` untouched.
template <class Encode>
void writeAtomically(const std::string& path, Encode encode) {
  std::string tmpl = path + ".tmp-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = mkstemp(buf.data());
  if (fd < 0) throw InputError(path + ": cannot write file: " + std::strerror(errno));
  const std::string tmp(buf.data());
  std::FILE* f = fdopen(fd, "wb");
  if (!f) {
    ::close(fd);
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write file: " + std::strerror(errno));
  }
  PngSink sink{f};
  const int ok = encode(&sink);
  const bool bad = !ok || sink.failed;
  if (std::fclose(f) != 0 || bad) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write file: " + (bad ? "write failed" : std::strerror(errno)));
  }
  ::chmod(tmp.c_str(), 0644);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write file: " + std::strerror(e));
  }
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  writeAtomically(path, [&](PngSink* sink) {
    writeCallback(sink, const_cast<char*>(bytes.data()), static_cast<int>(bytes.size()));
    return 1;
  });
}

void writePng(const Image8& img, const std::string& path) {
  const std::string bytes = encodePng(img.rgb.data(), img.width, img.height);
  writeAtomically(path, [&](PngSink* sink) {
    writeCallback(sink, const_cast<char*>(bytes.data()), static_cast<int>(bytes.size()));
    return 1;
  });
}

void writeJpeg(const Image8& img, const std::string& path, int quality) {
  writeAtomically(path, [&](PngSink* sink) {
    return stbi_write_jpg_to_func(writeCallback, sink, img.width, img.height, 3, img.rgb.data(),
                                  quality);
  });
}

Image8 readImage8(const std::string& path) {
  if (std::FILE* probe = std::fopen(path.c_str(), "rb")) {
    std::fclose(probe);
  } else {
    throw InputError(path + ": cannot read image: " + std::strerror(errno));
  }
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
  if (!data) throw InputError(path + ": cannot read image: " + stbi_failure_reason());
  Image8 img;
  img.width = w;
  img.height = h;
  img.rgb.assign(data, data + static_cast<std::size_t>(w) * h * 3);
  stbi_image_free(data);
  return img;
}

void blit(Image& dst, const Image& src, int x, int y) {
  for (int j = 0; j < src.height; ++j) {
    const int yy = y + j;
    if (yy < 0 || yy >= dst.height) continue;
    for (int i = 0; i < src.width; ++i) {
      const int xx = x + i;
      if (xx < 0 || xx >= dst.width) continue;
      dst.at(xx, yy) = src.at(i, j);
    }
  }
}

}  // namespace illum
