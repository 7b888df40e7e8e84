#include "illum/io/png_writer.h"

#include <zlib.h>
#include "illum/parallel.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include "illum/error.h"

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
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + start),
                          static_cast<uInt>(out.size() - start));
  put32(out, static_cast<std::uint32_t>(crc));
}

struct Band {
  std::string deflated;
  uLong adler = 1;
  std::size_t length = 0;
};

// Rows [y0, y1) of `rows` (whose row y0 is rows[0]) filtered and deflated as one raw deflate
// segment: a full flush, or the stream's end for the last band. `above` is the row before y0
// (nullptr for the image's first row, which gets filter None).
Band compressBand(const std::uint8_t* rows, const std::uint8_t* above, std::size_t stride,
                  int count, bool last) {
  const std::size_t row = stride + 1;
  std::string raw(static_cast<std::size_t>(count) * row, '\0');
  for (int y = 0; y < count; ++y) {
    char* dst = &raw[static_cast<std::size_t>(y) * row];
    const std::uint8_t* cur = rows + static_cast<std::size_t>(y) * stride;
    const std::uint8_t* up = y > 0 ? cur - stride : above;
    if (!up) {
      dst[0] = 0;  // filter None
      std::copy(cur, cur + stride, dst + 1);
    } else {
      dst[0] = 2;  // filter Up: the difference with the row above
      for (std::size_t i = 0; i < stride; ++i) dst[1 + i] = static_cast<char>(cur[i] - up[i]);
    }
  }
  Band band;
  band.length = raw.size();
  band.adler =
      adler32(1L, reinterpret_cast<const Bytef*>(raw.data()), static_cast<uInt>(raw.size()));
  z_stream z{};
  if (deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw BackendError("zlib: deflateInit2 failed");
  band.deflated.resize(deflateBound(&z, static_cast<uLong>(raw.size())) + 16);
  z.next_in = reinterpret_cast<Bytef*>(raw.data());
  z.avail_in = static_cast<uInt>(raw.size());
  z.next_out = reinterpret_cast<Bytef*>(band.deflated.data());
  z.avail_out = static_cast<uInt>(band.deflated.size());
  const int rc = deflate(&z, last ? Z_FINISH : Z_FULL_FLUSH);
  band.deflated.resize(band.deflated.size() - z.avail_out);
  deflateEnd(&z);
  if (rc != (last ? Z_STREAM_END : Z_OK)) throw BackendError("zlib: deflate failed");
  return band;
}

constexpr int kRowsPerBand = 64;

}  // namespace

PngEncoder::PngEncoder(int width, int height, Sink out)
    : width_(width), height_(height), out_(std::move(out)) {
  std::string ihdr;
  put32(ihdr, static_cast<std::uint32_t>(width));
  put32(ihdr, static_cast<std::uint32_t>(height));
  ihdr += std::string("\x08\x02\x00\x00\x00",
                      5);  // 8 bits, RGB, deflate, adaptive filters, no interlace
  out_("\x89PNG\r\n\x1a\n", 8);
  chunk("IHDR", ihdr);
}

void PngEncoder::chunk(const char type[4], const std::string& data) {
  std::string c;
  ::illum::chunk(c, type, data);
  out_(c.data(), c.size());
}

void PngEncoder::addRows(const std::uint8_t* rgb, int rows) {
  if (rows <= 0) return;
  assert(rowsDone_ + rows <= height_ && "PngEncoder: more rows than the height");
  const std::size_t stride = static_cast<std::size_t>(width_) * 3;
  const int bands = (rows + kRowsPerBand - 1) / kRowsPerBand;
  std::vector<Band> out(static_cast<std::size_t>(bands));
  illum::parallelFor(0, bands, [&](int b) {
    const int y0 = b * kRowsPerBand, y1 = std::min(rows, y0 + kRowsPerBand);
    const std::uint8_t* first = rgb + static_cast<std::size_t>(y0) * stride;
    const std::uint8_t* above =
        y0 > 0 ? first - stride : (rowsDone_ > 0 ? lastRow_.data() : nullptr);
    out[static_cast<std::size_t>(b)] =
        compressBand(first, above, stride, y1 - y0, rowsDone_ + y1 == height_);
  });
  // The zlib stream: header (deflate, 32K window, fastest) once, then the bands.
  std::string idat;
  if (!headerWritten_) {
    idat.push_back(0x78);
    idat.push_back(0x01);
    headerWritten_ = true;
  }
  for (const Band& b : out) {
    idat += b.deflated;
    adler_ = adler32_combine(adler_, b.adler, static_cast<z_off_t>(b.length));
  }
  rowsDone_ += rows;
  lastRow_.assign(rgb + static_cast<std::size_t>(rows - 1) * stride,
                  rgb + static_cast<std::size_t>(rows) * stride);
  chunk("IDAT", idat);
}

void PngEncoder::finish() {
  assert(rowsDone_ == height_ && "PngEncoder: fewer rows than the height");
  std::string tail;  // the Adler-32 of the whole stream ends the zlib data
  put32(tail, static_cast<std::uint32_t>(adler_));
  chunk("IDAT", tail);
  chunk("IEND", "");
}

std::string encodePng(const std::uint8_t* rgb, int width, int height) {
  std::string png;
  PngEncoder enc(width, height, [&png](const char* d, std::size_t n) { png.append(d, n); });
  enc.addRows(rgb, height);
  enc.finish();
  return png;
}

}  // namespace illum
