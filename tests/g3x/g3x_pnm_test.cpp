// libg3x's PNM images (include/g3x/g3x_pnm.h): round trips of every kind, a hand-written P1
// file, the 16-multiple crop, g3x_ImageRead's flip and reuse, errors.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "g3x/g3x_pnm.h"

namespace {

std::string scratch() {
  static std::string dir = [] {
    char t[] = "/tmp/g3x-pnm-XXXXXX";
    return std::string(mkdtemp(t));
  }();
  return dir;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<uchar> bytes(const G3Xpnm* img) { return std::vector<uchar>(img->map, img->end); }

}  // namespace

TEST(G3xPnm, RoundTripsOfEveryKind) {
  G3Xpnm* rgb = nullptr;
  ASSERT_TRUE(g3x_PnmAlloc(&rgb, 3, 2, 3, 256));
  EXPECT_EQ(rgb->end - rgb->map, 18);
  for (int i = 0; i < 18; ++i) rgb->map[i] = static_cast<uchar>(i * 14);
  G3Xpnm* grey = nullptr;
  ASSERT_TRUE(g3x_PnmAlloc(&grey, 3, 2, 1, 256));
  const uchar g[6] = {0, 255, 255, 0, 7, 255};
  std::copy(g, g + 6, grey->map);
  char comment[] = "a test";
  for (char mode : {'3', '6'}) {
    const std::string f = scratch() + "/rgb" + mode + ".ppm";
    ASSERT_TRUE(g3x_PnmWrite(rgb, f.c_str(), mode, comment));
    G3Xpnm* back = nullptr;
    ASSERT_TRUE(g3x_PnmRead(&back, f.c_str(), G3X_NO_MPEG_SETUP));
    EXPECT_EQ(back->mode, mode);
    EXPECT_EQ(back->width, 3);
    EXPECT_EQ(back->height, 2);
    EXPECT_EQ(back->layer, 3);
    EXPECT_EQ(back->depth, 256);
    EXPECT_EQ(bytes(back), bytes(rgb));
    EXPECT_TRUE(g3x_PnmFree(&back));
    EXPECT_EQ(back, nullptr);
  }
  for (char mode : {'2', '5'}) {
    const std::string f = scratch() + "/grey" + mode + ".pgm";
    ASSERT_TRUE(g3x_PnmWrite(grey, f.c_str(), mode, comment));
    G3Xpnm* back = nullptr;
    ASSERT_TRUE(g3x_PnmRead(&back, f.c_str(), G3X_NO_MPEG_SETUP));
    EXPECT_EQ(back->layer, 1);
    EXPECT_EQ(bytes(back), bytes(grey));
    g3x_PnmFree(&back);
  }
  // Bitmaps: P4 reads back as 0 / 255 (libg3x's conversion), P1 as 0 / 1.
  const std::string f4 = scratch() + "/bits.pbm";
  ASSERT_TRUE(g3x_PnmWrite(grey, f4.c_str(), '4', comment));
  G3Xpnm* bits = nullptr;
  ASSERT_TRUE(g3x_PnmRead(&bits, f4.c_str(), G3X_NO_MPEG_SETUP));
  EXPECT_EQ(bytes(bits), (std::vector<uchar>{0, 255, 255, 0, 255, 255}));
  const std::string f1 = scratch() + "/bits1.pbm";
  ASSERT_TRUE(g3x_PnmWrite(grey, f1.c_str(), '1', comment));
  ASSERT_TRUE(g3x_PnmRead(&bits, f1.c_str(), G3X_NO_MPEG_SETUP));
  EXPECT_EQ(bytes(bits), (std::vector<uchar>{0, 1, 1, 0, 1, 1}));
  g3x_PnmFree(&bits);
  g3x_PnmFree(&rgb);
  g3x_PnmFree(&grey);
}

TEST(G3xPnm, HandWrittenFilesAndTheCrop) {
  // P1 with a comment and digits with and without spaces.
  const std::string p1 = scratch() + "/hand.pbm";
  writeText(p1, "P1\n# made by hand\n4 2\n0101\n1 0 0 1\n");
  G3Xpnm* img = nullptr;
  ASSERT_TRUE(g3x_PnmRead(&img, p1.c_str(), G3X_NO_MPEG_SETUP));
  EXPECT_EQ(img->mode, '1');
  EXPECT_EQ(bytes(img), (std::vector<uchar>{0, 1, 0, 1, 1, 0, 0, 1}));
  // P2 with a maximum value of 15: depth = 16.
  const std::string p2 = scratch() + "/hand.pgm";
  writeText(p2, "P2 2 2 15\n0 5\n10 15\n");
  ASSERT_TRUE(g3x_PnmRead(&img, p2.c_str(), G3X_NO_MPEG_SETUP));
  EXPECT_EQ(img->depth, 16);
  EXPECT_EQ(bytes(img), (std::vector<uchar>{0, 5, 10, 15}));
  // 20 x 18 cropped to its top-left 16 x 16 with G3X_MPEG_SETUP.
  std::string p5 = "P5\n20 18\n255\n";
  for (int y = 0; y < 18; ++y)
    for (int x = 0; x < 20; ++x) p5 += static_cast<char>(y * 20 + x < 256 ? y * 20 + x : 7);
  writeText(scratch() + "/big.pgm", p5);
  ASSERT_TRUE(g3x_PnmRead(&img, (scratch() + "/big.pgm").c_str(), G3X_MPEG_SETUP));
  EXPECT_EQ(img->width, 16);
  EXPECT_EQ(img->height, 16);
  EXPECT_EQ(img->map[0], 0);
  EXPECT_EQ(img->map[16], 20);  // row 1 starts with pixel (0, 1) = 20
  EXPECT_EQ(img->map[17], 21);
  g3x_PnmFree(&img);
}

TEST(G3xPnm, ImageReadFlipsAndKeeps) {
  // A 2 x 2 PPM: rows (red, green) then (blue, white); g3x_ImageRead puts the bottom row first.
  const std::string f = scratch() + "/four.ppm";
  writeText(f, std::string("P6\n2 2\n255\n") +
                   std::string("\xff\x00\x00\x00\xff\x00\x00\x00\xff\xff\xff\xff", 12));
  G3Xpnm* img = nullptr;
  ASSERT_TRUE(g3x_ImageRead(&img, f.c_str(), G3X_NO_MPEG_SETUP, G3X_RELOAD));
  EXPECT_EQ(img->layer, 3);
  EXPECT_EQ(bytes(img), (std::vector<uchar>{0, 0, 255, 255, 255, 255, 255, 0, 0, 0, 255, 0}));
  g3x_PnmFree(&img);
  G3Xpnm *a = nullptr, *b = nullptr;
  ASSERT_TRUE(g3x_ImageRead(&a, f.c_str(), G3X_NO_MPEG_SETUP, G3X_NO_RELOAD));
  ASSERT_TRUE(g3x_ImageRead(&b, f.c_str(), G3X_NO_MPEG_SETUP, G3X_NO_RELOAD));
  EXPECT_EQ(a, b);  // read once, the same image given back
  EXPECT_TRUE(g3x_PnmFree(&a));
  EXPECT_EQ(b->map[0], 0);  // still there for b
}

TEST(G3xPnm, ErrorsLeaveNothingBehind) {
  G3Xpnm* img = nullptr;
  EXPECT_FALSE(g3x_PnmRead(&img, (scratch() + "/missing.ppm").c_str(), G3X_NO_MPEG_SETUP));
  writeText(scratch() + "/not.ppm", "GIF89a");
  EXPECT_FALSE(g3x_PnmRead(&img, (scratch() + "/not.ppm").c_str(), G3X_NO_MPEG_SETUP));
  EXPECT_EQ(img, nullptr);
  EXPECT_FALSE(
      g3x_ImageRead(&img, (scratch() + "/not.ppm").c_str(), G3X_NO_MPEG_SETUP, G3X_RELOAD));
  ASSERT_TRUE(g3x_PnmAlloc(&img, 2, 2, 3, 256));
  char none[] = "";
  const std::string nowhere = scratch() + "/no/such/dir/out.ppm";
  EXPECT_FALSE(g3x_PnmWrite(img, nowhere.c_str(), '6', none));
  EXPECT_FALSE(g3x_PnmWrite(img, (scratch() + "/bad.ppm").c_str(), '5', none));  // 3 layers as P5
  EXPECT_FALSE(g3x_PnmWrite(img, (scratch() + "/bad.ppm").c_str(), '9', none));
  EXPECT_NE(access((scratch() + "/bad.ppm").c_str(), F_OK), 0);
  EXPECT_FALSE(g3x_PnmWrite(nullptr, (scratch() + "/null.ppm").c_str(), '6', none));
  EXPECT_FALSE(g3x_PnmAlloc(&img, 0, 2, 3, 256));
  g3x_PnmFree(&img);
  EXPECT_FALSE(g3x_PnmFree(&img));
}
