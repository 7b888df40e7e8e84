// Images: 8-bit conversion (clamp, round to nearest), PNG round trips, atomic writes.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "illum/error.h"
#include "illum/image.h"
#include "illum/io/image_file.h"

using namespace illum;
namespace fs = std::filesystem;

TEST(Image, ToByteClampsThenRoundsToNearest) {
  EXPECT_EQ(toByte(-0.5f), 0);
  EXPECT_EQ(toByte(0.0f), 0);
  EXPECT_EQ(toByte(1.0f / 255.0f * 0.49f), 0);
  EXPECT_EQ(toByte(1.0f / 255.0f * 0.51f), 1);
  EXPECT_EQ(toByte(0.5f), 128);  // 127.5 rounds up
  EXPECT_EQ(toByte(0.7f), 179);  // 178.5 -> 179
  EXPECT_EQ(toByte(1.0f), 255);
  EXPECT_EQ(toByte(7.0f), 255);
  EXPECT_EQ(toByte(std::nanf("")), 0);
}

TEST(Image, SrgbOptionEncodesTheTransferCurve) {
  Image img(1, 1, glm::vec3(0.5f, 0.0f, 1.0f));
  const Image8 lin = to8bit(img), srgb = to8bit(img, true);
  EXPECT_EQ(lin.rgb[0], 128);
  EXPECT_EQ(srgb.rgb[0], 188);  // 1.055·0.5^(1/2.4) − 0.055 = 0.7354 -> 187.5 -> 188
  EXPECT_EQ(srgb.rgb[1], 0);
  EXPECT_EQ(srgb.rgb[2], 255);
}

TEST(Image, PngRoundTripIsLossless) {
  fs::create_directories(ILLUM_TEST_TMP);
  const std::string path = std::string(ILLUM_TEST_TMP) + "/roundtrip.png";
  Image8 img;
  img.width = 131;
  img.height = 197;  // several compression bands, odd sizes
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  std::mt19937 rng(42);
  for (std::size_t i = 0; i < img.rgb.size(); ++i)
    img.rgb[i] = static_cast<std::uint8_t>(i % 7 == 0 ? rng() : (i / 3) % 256);
  writePng(img, path);
  const Image8 back = readImage8(path);
  ASSERT_EQ(back.width, img.width);
  ASSERT_EQ(back.height, img.height);
  EXPECT_EQ(back.rgb, img.rgb);
  for (const auto& e : fs::directory_iterator(ILLUM_TEST_TMP))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Image, FailedWriteLeavesNothingAndThrowsInputError) {
  Image8 img;
  img.width = img.height = 2;
  img.rgb.assign(12, 0);
  EXPECT_THROW(writePng(img, "/nonexistent-dir/x.png"), InputError);
  EXPECT_THROW(writeJpeg(img, "/nonexistent-dir/x.jpg"), InputError);
}

TEST(Image, WriteFileAtomicallyWritesTheBytesOrNothing) {
  fs::create_directories(ILLUM_TEST_TMP);
  const std::string path = std::string(ILLUM_TEST_TMP) + "/bytes.bin";
  const std::string bytes("P5\n1 2\n255\n\0\xff", 13);
  writeFileAtomically(path, bytes);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  char back[32];
  const std::size_t n = std::fread(back, 1, sizeof back, f);
  std::fclose(f);
  EXPECT_EQ(std::string(back, n), bytes);
  for (const auto& e : fs::directory_iterator(ILLUM_TEST_TMP))  // no temporary file left
    EXPECT_EQ(e.path().filename().string().find("bytes.bin.tmp"), std::string::npos);
  EXPECT_THROW(writeFileAtomically("/nonexistent-dir/x.bin", bytes), InputError);
}
