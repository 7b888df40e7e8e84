// libg3x's image readers under bad input: g3x_PnmRead and g3x_ImageRead refuse wrong headers
// (maximum value 0 or above 65535, negative or huge sizes), truncated and bad data, and files
// that are not regular, with false and one message naming the file, the line of a PNM header or
// ASCII value, and the reason; they allocate nothing a header merely declares.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <string>

#include "g3x/g3x_pnm.h"

namespace {

std::string scratch() {
  static std::string dir = [] {
    char t[] = "/tmp/g3x-pnm-read-XXXXXX";
    return std::string(mkdtemp(t));
  }();
  return dir;
}

std::string writeFile(const std::string& name, const std::string& bytes) {
  const std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// What g3x_PnmRead (or g3x_ImageRead) says about `path`, its result in `ok`.
std::string pnmReadSays(const std::string& path, bool& ok, bool imageRead = false) {
  G3Xpnm* img = nullptr;
  testing::internal::CaptureStderr();
  ok = imageRead ? g3x_ImageRead(&img, path.c_str(), G3X_NO_MPEG_SETUP, G3X_RELOAD)
                 : g3x_PnmRead(&img, path.c_str(), G3X_NO_MPEG_SETUP);
  const std::string said = testing::internal::GetCapturedStderr();
  if (ok) g3x_PnmFree(&img);
  EXPECT_EQ(img, nullptr);
  return said;
}

// The message g3x_PnmRead prints for a file of these bytes; it must fail.
std::string refusal(const std::string& name, const std::string& bytes, bool imageRead = false) {
  bool ok = true;
  const std::string said = pnmReadSays(writeFile(name, bytes), ok, imageRead);
  EXPECT_FALSE(ok) << name;
  return said;
}

std::string place(const std::string& name) { return "[g3x] " + scratch() + "/" + name; }

// A PNG's signature and IHDR chunk (nothing after: the size is checked first).
std::string pngHeader(std::uint32_t w, std::uint32_t h) {
  std::string s("\x89PNG\r\n\x1a\n", 8);
  s += std::string("\0\0\0\x0d", 4) + "IHDR";
  for (std::uint32_t v : {w, h})
    for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xff);
  s += std::string("\x08\x02\0\0\0", 5) + std::string(4, '\0');
  return s;
}

}  // namespace

TEST(G3xPnmRead, HeaderValuesOutOfRange) {
  EXPECT_EQ(refusal("max0.ppm", std::string("P6\n2 2\n0\n") + std::string(12, '\0')),
            place("max0.ppm") + ":3: the maximum value must be 1 to 65535, got 0\n");
  EXPECT_EQ(refusal("max70000.pgm", std::string("P5\n2 2\n70000\n") + std::string(8, '\0')),
            place("max70000.pgm") + ":3: the maximum value must be 1 to 65535, got 70000\n");
  EXPECT_EQ(refusal("negative.ppm", std::string("P6\n-2 2\n255\n") + std::string(12, '\0')),
            place("negative.ppm") + ":2: the width must be a whole number, got \"-2\"\n");
  EXPECT_EQ(refusal("zero.pbm", "P1\n4 0\n"),
            place("zero.pbm") + ":2: the height must be 1 to 1000000000, got 0\n");
  EXPECT_EQ(refusal("nothing.pgm", "P2\n# only a comment\n"),
            place("nothing.pgm") + ":3: the header ends before the width\n");
  EXPECT_EQ(refusal("gif.ppm", "GIF89a"),
            place("gif.ppm") + ": not a PNM image (it must start with P1 to P6)\n");
  EXPECT_EQ(refusal("deep.pgm", std::string("P5\n1 1\n1000\n\x03\xe8", 13)),
            place("deep.pgm") +
                ": a 16-bit PNM (maximum value 1000): g3x_PnmRead reads 8 bits at most, "
                "g3x_ImageRead reads it\n");
}

TEST(G3xPnmRead, HugeSizesAllocateNothing) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(
      refusal("huge.ppm", std::string("P6\n100000 100000\n255\n") + std::string(5, '\0')),
      place("huge.ppm") +
          ":2: the image is 100000 x 100000 pixels, larger than the 16384 x 16384 accepted\n");
  EXPECT_EQ(refusal("big.ppm", std::string("P6\n16384 16384\n255\n") + std::string(5, '\0')),
            place("big.ppm") +
                ": truncated: its 16384 x 16384 pixels take at least 805306368 "
                "bytes, the file has 5 after the header\n");
  EXPECT_EQ(
      refusal("overflow.pgm", "P5\n99999999999999999999 2\n255\n"),
      place("overflow.pgm") + ":2: the width must be 1 to 1000000000, got 99999999999999999999\n");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(G3xPnmRead, TruncatedAndBadData) {
  EXPECT_EQ(refusal("short.ppm", std::string("P6\n2 2\n255\n") + std::string(5, '\0')),
            place("short.ppm") +
                ": truncated: its 2 x 2 pixels take at least 12 bytes, the file has 5 after the "
                "header\n");
  // Enough bytes for 12 values, but 11 of them (the rest blanks).
  EXPECT_EQ(refusal("short_ascii.ppm", "P3\n2 2\n255\n0 0 0 0 0 0 0 0 0 0 0              \n"),
            place("short_ascii.ppm") + ": truncated: 11 of the 12 values of its 2 x 2 pixels\n");
  EXPECT_EQ(refusal("above.pgm", "P2\n2 1\n15\n3\n16\n"),
            place("above.pgm") + ":5: value 16 is above the maximum value 15\n");
  EXPECT_EQ(refusal("word.ppm", "P3\n1 1\n255\n1 x 3\n"),
            place("word.ppm") + ":4: expected a pixel value (0 to 255), got 'x'\n");
  EXPECT_EQ(refusal("bits.pbm", "P1\n2 1\n0 2\n"),
            place("bits.pbm") + ":3: expected 0 or 1, got '2'\n");
  EXPECT_EQ(refusal("minus.pgm", "P2\n2 1\n255\n1 -1\n"),
            place("minus.pgm") + ":4: expected a pixel value (0 to 255), got '-'\n");
  // Comments may come between values; the lines still count.
  G3Xpnm* img = nullptr;
  ASSERT_TRUE(g3x_PnmRead(
      &img, writeFile("comments.pgm", "P2\n2 2 # size\n15\n1 # a\n# b\n2\n3 4\n").c_str(),
      G3X_NO_MPEG_SETUP));
  EXPECT_EQ(std::vector<uchar>(img->map, img->end), (std::vector<uchar>{1, 2, 3, 4}));
  g3x_PnmFree(&img);
}

TEST(G3xPnmRead, OnlyRegularFiles) {
  bool ok = true;
  EXPECT_EQ(pnmReadSays("/dev/zero", ok), "[g3x] /dev/zero: cannot open (not a regular file)\n");
  EXPECT_FALSE(ok);
  EXPECT_EQ(pnmReadSays("/dev/zero", ok, true),
            "[g3x] /dev/zero: cannot read image: not a regular file\n");
  EXPECT_FALSE(ok);
  const std::string fifo = scratch() + "/fifo.ppm";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(pnmReadSays(fifo, ok), "[g3x] " + fifo + ": cannot open (not a regular file)\n");
  unlink(fifo.c_str());
}

TEST(G3xPnmRead, ImageReadChecksSizesAndData) {
  EXPECT_EQ(refusal("huge.png", pngHeader(40000, 40000), true),
            place("huge.png") +
                ": the image is 40000 x 40000 pixels, larger than the 16384 x 16384 accepted\n");
  EXPECT_EQ(refusal("max0_image.ppm", std::string("P6\n2 2\n0\n") + std::string(12, '\0'), true),
            place("max0_image.ppm") + ":3: the maximum value must be 1 to 65535, got 0\n");
  EXPECT_EQ(refusal("short_image.ppm", std::string("P6\n2 2\n255\n") + std::string(5, '\0'), true),
            place("short_image.ppm") +
                ": truncated: its 2 x 2 pixels take 12 bytes, the file has 5 after the header\n");
  const std::string corrupt = refusal("corrupt.png", pngHeader(4, 4) + "garbage, no IDAT", true);
  EXPECT_EQ(
      corrupt.rfind(place("corrupt.png") + ": cannot read image: corrupt or truncated data", 0), 0u)
      << corrupt;
  // Smaller than 16 pixels: nothing is left to crop to with G3X_MPEG_SETUP.
  const std::string tiny =
      writeFile("tiny.ppm", std::string("P6\n2 2\n255\n") + std::string(12, '\0'));
  G3Xpnm* img = nullptr;
  testing::internal::CaptureStderr();
  EXPECT_FALSE(g3x_ImageRead(&img, tiny.c_str(), G3X_MPEG_SETUP, G3X_RELOAD));
  EXPECT_FALSE(g3x_PnmRead(&img, tiny.c_str(), G3X_MPEG_SETUP));
  const std::string said = testing::internal::GetCapturedStderr();
  const std::string why = ": 2 x 2 pixels, too small to crop to multiples of 16 (G3X_MPEG_SETUP)\n";
  EXPECT_EQ(said, "[g3x] " + tiny + why + "[g3x] " + tiny + why);
  EXPECT_EQ(img, nullptr);
}
