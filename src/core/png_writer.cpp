#include "png_writer.h"

#include <tbb/parallel_for.h>
#include <zlib.h>

#include <algorithm>
#include <stdexcept>

namespace illum {
namespace {

void put32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s.push_back(static_cast<char>((v >> shift) & 0xFF));
}

// A chunk: length, type, data, CRC-32 of type + data (PNG spec §5.3).
void chunk(std::string& out, const char type[4], const std::string& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type, 4);
  out += data;
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + start), static_cast<uInt>(out.size() - start));
  put32(out, static_cast<std::uint32_t>(crc));
}

struct Band {
  std::string deflated;
  uLong adler = 1;
  std::size_t length = 0;
};

}  // namespace

std::string encodePng(const std::uint8_t* rgb, int width, int height) {
  const std::size_t stride = static_cast<std::size_t>(width) * 3, row = stride + 1;
  // Bands of rows compressed independently: raw deflate ending in a full flush, except the
  // last band which finishes the stream.
  const int rowsPerBand = std::max(1, std::min(height, 64));
  const int bands = (height + rowsPerBand - 1) / rowsPerBand;
  std::vector<Band> out(static_cast<std::size_t>(bands));
  tbb::parallel_for(0, bands, [&](int b) {
    const int y0 = b * rowsPerBand, y1 = std::min(height, y0 + rowsPerBand);
    std::string raw(static_cast<std::size_t>(y1 - y0) * row, '\0');
    for (int y = y0; y < y1; ++y) {
      char* dst = &raw[static_cast<std::size_t>(y - y0) * row];
      const std::uint8_t* cur = rgb + static_cast<std::size_t>(y) * stride;
      if (y == 0) {
        dst[0] = 0;  // filter None
        std::copy(cur, cur + stride, dst + 1);
      } else {
        dst[0] = 2;  // filter Up: the difference with the row above
        const std::uint8_t* up = cur - stride;
        for (std::size_t i = 0; i < stride; ++i) dst[1 + i] = static_cast<char>(cur[i] - up[i]);
      }
    }
    Band& band = out[static_cast<std::size_t>(b)];
    band.length = raw.size();
    band.adler = adler32(1L, reinterpret_cast<const Bytef*>(raw.data()), static_cast<uInt>(raw.size()));
    z_stream z{};
    if (deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
      throw std::runtime_error("zlib: deflateInit2 failed");
    band.deflated.resize(deflateBound(&z, static_cast<uLong>(raw.size())) + 16);
    z.next_in = reinterpret_cast<Bytef*>(raw.data());
    z.avail_in = static_cast<uInt>(raw.size());
    z.next_out = reinterpret_cast<Bytef*>(band.deflated.data());
    z.avail_out = static_cast<uInt>(band.deflated.size());
    const int rc = deflate(&z, b == bands - 1 ? Z_FINISH : Z_FULL_FLUSH);
    band.deflated.resize(band.deflated.size() - z.avail_out);
    deflateEnd(&z);
    if (rc != (b == bands - 1 ? Z_STREAM_END : Z_OK)) throw std::runtime_error("zlib: deflate failed");
  });
  // The zlib stream: header (deflate, 32K window, fastest), the bands, the combined Adler-32.
  std::string idat;
  idat.push_back(0x78);
  idat.push_back(0x01);
  uLong adler = 1;
  for (const Band& b : out) {
    idat += b.deflated;
    adler = adler32_combine(adler, b.adler, static_cast<z_off_t>(b.length));
  }
  put32(idat, static_cast<std::uint32_t>(adler));

  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put32(ihdr, static_cast<std::uint32_t>(width));
  put32(ihdr, static_cast<std::uint32_t>(height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, adaptive filters, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", idat);
  chunk(png, "IEND", "");
  return png;
}

}  // namespace illum
