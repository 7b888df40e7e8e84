// Image files for textures (illum::readImageFile, loadImageTexture): good files read exactly;
// too large, corrupt, truncated or non-regular ones are refused with a message naming the file
// and the reason (and the line of a PNM header), before anything large is allocated.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include "scratch_files.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "illum/error.h"
#include "illum/image.h"
#include "illum/io/image_file.h"
#include "illum/texture.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

std::string tmpPath(const std::string& name) { return test::scratchPath("texture_read", name); }
std::string writeFile(const std::string& name, const std::string& bytes) {
  return test::writeScratch("texture_read", name, bytes);
}

std::string errorOf(const std::string& path) {
  try {
    readImageFile(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string errorFor(const std::string& name, const std::string& bytes) {
  return errorOf(writeFile(name, bytes));
}

// The first 33 bytes of a PNG: its signature and an IHDR chunk of the given size (8-bit RGB).
// stb_image does not check CRCs; nothing past the header is needed to test the size checks.
std::string pngHeader(std::uint32_t w, std::uint32_t h) {
  std::string s("\x89PNG\r\n\x1a\n", 8);
  s += std::string("\0\0\0\x0d", 4) + "IHDR";
  for (std::uint32_t v : {w, h})
    for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xff);
  s += std::string("\x08\x02\0\0\0", 5) + std::string(4, '\0');
  return s;
}

TEST(TextureRead, GoodFilesReadExactly) {
  Image8 img;
  img.width = 3;
  img.height = 2;
  for (int i = 0; i < 18; ++i) img.rgb.push_back(static_cast<std::uint8_t>(i * 13));
  const std::string png = tmpPath("good.png");
  writePng(img, png);
  const Image8 back = readImageFile(png);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgb, img.rgb);
  const std::string ppm = writeFile(
      "good.ppm", std::string("P6\n# a comment\n2 1\n255\n") + "\x01\x02\x03\xfd\xfe\xff");
  EXPECT_EQ(readImageFile(ppm).rgb, (std::vector<std::uint8_t>{1, 2, 3, 253, 254, 255}));
  const Texture t = loadImageTexture(png);
  ASSERT_EQ(t.kind, Texture::Kind::Image);
  EXPECT_EQ(t.image->width, 3);
  EXPECT_FLOAT_EQ(t.image->pixels[1].x, 39.0f / 255.0f);
}

TEST(TextureRead, OnlyRegularFiles) {
  EXPECT_EQ(errorOf("/dev/zero"), "/dev/zero: cannot read image: not a regular file");
  const std::string dir = tmpPath("a_folder.png");
  fs::create_directories(dir);
  EXPECT_EQ(errorOf(dir), dir + ": cannot read image: is a directory");
  const std::string missing = tmpPath("missing.png");
  EXPECT_EQ(errorOf(missing), missing + ": cannot read image: No such file or directory");
  const std::string fifo = tmpPath("fifo.png");
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf(fifo), fifo + ": cannot read image: not a regular file");  // no wait
  fs::remove(fifo);
  EXPECT_EQ(errorFor("empty.png", ""),
            tmpPath("empty.png") + ": cannot read image: the file is empty");
}

TEST(TextureRead, SizesAreCheckedBeforeDecoding) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(errorFor("huge.png", pngHeader(40000, 40000)),
            tmpPath("huge.png") +
                ": the image is 40000 x 40000 pixels, larger than the 16384 x 16384 accepted");
  EXPECT_EQ(errorFor("wide.png", pngHeader(16385, 1)),
            tmpPath("wide.png") +
                ": the image is 16385 x 1 pixels, larger than the 16384 x 16384 accepted");
  EXPECT_EQ(errorFor("enormous.png", pngHeader(0x7fffffff, 0x7fffffff)),
            tmpPath("enormous.png") +
                ": the image is 2147483647 x 2147483647 pixels, larger "
                "than the 16384 x 16384 accepted");
  EXPECT_EQ(errorFor("zero.png", pngHeader(0, 5)),
            tmpPath("zero.png") + ": the image is 0 x 5 pixels, an empty image");
  // 16384 x 16384 itself passes the size check, then fails for its missing data.
  EXPECT_EQ(errorFor("edge.png", pngHeader(16384, 16384)),
            tmpPath("edge.png") +
                ": the header declares 16384 x 16384 pixels, more than 33 bytes can hold");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

// stb_image fills an image whose data ends early, so a few bytes must not declare millions of
// pixels; well-compressed images stay well within the limit.
TEST(TextureRead, SizesMustFitTheFile) {
  std::string tga(18, '\0');  // run-length true colour, 12000 x 12000, 24 bits
  tga[2] = 10;
  tga[12] = static_cast<char>(12000 & 0xff);
  tga[13] = static_cast<char>(12000 >> 8);
  tga[14] = tga[12];
  tga[15] = tga[13];
  tga[16] = 24;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(errorFor("tiny.tga", tga + "\xff\x01\x02\x03"),
            tmpPath("tiny.tga") +
                ": the header declares 12000 x 12000 pixels, more than 22 bytes can hold");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  Image8 black;
  black.width = black.height = 2048;
  black.rgb.assign(std::size_t(2048) * 2048 * 3, 0);
  const std::string png = tmpPath("black.png");
  writePng(black, png);
  EXPECT_LT(fs::file_size(png), std::uintmax_t(100000));  // about 340 pixels a byte
  EXPECT_EQ(readImageFile(png).width, 2048);
}

TEST(TextureRead, CorruptOrTruncatedData) {
  Image8 img;
  img.width = 64;
  img.height = 64;
  for (int i = 0; i < 64 * 64 * 3; ++i)
    img.rgb.push_back(static_cast<std::uint8_t>(i * 7919 % 251));
  const std::string png = tmpPath("whole.png");
  writePng(img, png);
  std::string bytes;
  {
    std::ifstream in(png, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string half = errorFor("half.png", bytes.substr(0, bytes.size() / 2));
  EXPECT_EQ(
      half.rfind(
          tmpPath("half.png") + ": cannot read image: corrupt or truncated data (stb_image: ", 0),
      0u)
      << half;
  EXPECT_EQ(errorFor("text.png", "this is no image\n"),
            tmpPath("text.png") +
                ": cannot read image: not a format stb_image reads (PNG, JPEG, BMP, GIF, TGA, PSD, "
                "HDR, PIC, PNM P5/P6), or a corrupt header (stb_image: unknown image type)");
  // A JPEG cut short: stb_image may decode the part it has; either way no crash, and a refusal
  // names the file.
  const std::string jpg = tmpPath("whole.jpg");
  writeJpeg(img, jpg);
  std::ifstream in(jpg, std::ios::binary);
  const std::string jpeg((std::istreambuf_iterator<char>(in)), {});
  const std::string cut = errorFor("cut.jpg", jpeg.substr(0, jpeg.size() / 3));
  if (!cut.empty()) {
    EXPECT_EQ(cut.rfind(tmpPath("cut.jpg") + ": ", 0), 0u) << cut;
  }
}

// stb_image itself reads a PNM of maximum value 0, a negative size (as an empty image) and a
// truncated file (the rest black): our reading of the header refuses them.
TEST(TextureRead, PnmHeaders) {
  EXPECT_EQ(errorFor("max0.ppm", std::string("P6\n2 2\n0\n") + std::string(12, '\0')),
            tmpPath("max0.ppm") + ":3: the maximum value must be 1 to 65535, got 0");
  EXPECT_EQ(errorFor("max70000.ppm", std::string("P6\n2 2\n70000\n") + std::string(24, '\0')),
            tmpPath("max70000.ppm") + ":3: the maximum value must be 1 to 65535, got 70000");
  EXPECT_EQ(errorFor("negative.ppm", std::string("P6\n-2 2\n255\n") + std::string(12, '\0')),
            tmpPath("negative.ppm") + ":2: the width must be a whole number, got \"-2\"");
  EXPECT_EQ(errorFor("zero.pgm", std::string("P5 0 2 255\n")),
            tmpPath("zero.pgm") + ":1: the width must be 1 to 1000000000, got 0");
  EXPECT_EQ(errorFor("huge.ppm", std::string("P6\n100000 100000\n255\n") + std::string(5, '\0')),
            tmpPath("huge.ppm") +
                ":2: the image is 100000 x 100000 pixels, larger than the 16384 x 16384 accepted");
  // Bytes that are no digits (here NUL) are shown, not summed (a fuzzer found the overflow).
  EXPECT_EQ(errorFor("nul.ppm", std::string("P6\n2\0\0\0 2\n255\n", 13)),
            tmpPath("nul.ppm") + ":2: the width must be a whole number, got \"2???\"");
  EXPECT_EQ(errorFor("no_max.ppm", "P6\n2 2\n"),
            tmpPath("no_max.ppm") + ":3: the header ends before the maximum value");
  EXPECT_EQ(errorFor("truncated.ppm", std::string("P6\n2 2\n255\n") + std::string(5, '\0')),
            tmpPath("truncated.ppm") +
                ": truncated: its 2 x 2 pixels take 12 bytes, the file has 5 after the header");
  // 16-bit samples take 2 bytes each.
  EXPECT_EQ(errorFor("deep.pgm", std::string("P5\n2 2\n1000\n") + std::string(4, '\0')),
            tmpPath("deep.pgm") +
                ": truncated: its 2 x 2 pixels take 8 bytes, the file has 4 after the header");
  EXPECT_EQ(errorFor("edge.ppm", "P6\n16384 16384\n255\n"),
            tmpPath("edge.ppm") +
                ": truncated: its 16384 x 16384 pixels take 805306368 bytes, "
                "the file has 0 after the header");
  EXPECT_EQ(errorFor("ascii.ppm", "P3\n1 1\n255\n1 2 3\n"),
            tmpPath("ascii.ppm") +
                ": a P3 image: textures read the binary PNM kinds P5 and P6 (and PNG, JPEG, ...)");
  // Read here, not by stb_image (whose 16-bit PNM reading overruns its buffer), with its
  // values: 8-bit samples as they are, 16-bit ones by their high byte.
  const Image8 deep = readImageFile(writeFile(
      "deep_ok.ppm",
      std::string("P6\n2 1\n1000\n") + std::string("\x03\xe8\0\0\x01\0\x02\0\0\x10\0\0", 12)));
  EXPECT_EQ(deep.rgb, (std::vector<std::uint8_t>{3, 0, 1, 2, 0, 0}));
  const Image8 grey = readImageFile(writeFile("grey.pgm", "P5 2 1 15 \x05\x0f"));
  EXPECT_EQ(grey.rgb, (std::vector<std::uint8_t>{5, 5, 5, 15, 15, 15}));
}

TEST(TextureRead, TexturesGiveTheReasonToo) {
  try {
    loadImageTexture(writeFile("tex.ppm", "P6\n2 2\n0\n"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              tmpPath("tex.ppm") + ":3: the maximum value must be 1 to 65535, got 0");
  }
}

// Sampling never casts a NaN or a huge float to int: uv without meaning sample a corner.
TEST(TextureRead, SamplingAnyUv) {
  auto img = std::make_shared<Image>(2, 2, glm::vec3(0.5f));
  Texture t;
  t.kind = Texture::Kind::Image;
  t.image = img;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (glm::vec2 uv : {glm::vec2(nan, 0.5f), glm::vec2(inf, -inf), glm::vec2(3e38f, -3e38f),
                       glm::vec2(-1e-30f, 1e-45f)})
    EXPECT_EQ(t.sample(uv), glm::vec3(0.5f));
  Texture c;
  c.kind = Texture::Kind::Checker;
  c.scale = 8.0f;
  EXPECT_EQ(c.sample({1e30f, 0.0f}), c.colorA);  // floats this large are even
  EXPECT_EQ(c.sample({3e38f, 0.0f}), c.colorA);  // u·8 overflows to infinity
  EXPECT_EQ(c.sample({nan, 0.0f}), c.colorA);
  EXPECT_EQ(c.sample({-0.1f, 0.0f}), c.colorB);  // floor(-0.8) = -1: odd
}

}  // namespace
}  // namespace illum
