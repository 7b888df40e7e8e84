#pragma once
// PNG encoding with zlib, compressed in parallel row bands (each band its own deflate
// segment ending on a byte boundary, as pigz does), so that a 1920x1080 render is written in
// a few tens of milliseconds on all cores. The encoder takes the rows in order, a band at a
// time, so that a picture larger than memory can be written as it is rendered.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace illum {

/// Streams a PNG (8-bit RGB, filter "Up" on every row but the first, zlib level 1) to `out`.
class PngEncoder {
 public:
  using Sink = std::function<void(const char* data, std::size_t n)>;
  /// Writes the signature and header at once.
  PngEncoder(int width, int height, Sink out);
  /// Appends `rows` rows (3 bytes per pixel); the rows must total the height in the end
  /// (asserted). Throws BackendError when zlib fails.
  void addRows(const std::uint8_t* rgb, int rows);
  /// Writes the end of the stream; call once all rows were added (asserted).
  void finish();

 private:
  int width_, height_, rowsDone_ = 0;
  Sink out_;
  std::vector<std::uint8_t> lastRow_;  ///< the row above the next one (filter Up)
  unsigned long adler_ = 1;            ///< Adler-32 of the filtered rows so far
  bool headerWritten_ = false;
  void chunk(const char type[4], const std::string& data);
};

/// The PNG file bytes of an 8-bit RGB image (filter "Up" on every row, zlib level 1).
std::string encodePng(const std::uint8_t* rgb, int width, int height);

}  // namespace illum
