// Outputs that appear complete or not at all (illum/output_file.h), and the streamed PNG
// (PngEncoder, renderBands, renderPng) that gives the same pixels as the whole picture.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "illum/cpu/render.h"
#include "illum/error.h"
#include "illum/image.h"
#include "illum/io/image_file.h"
#include "illum/io/output_file.h"
#include "illum/io/png_writer.h"
#include "illum/scene_file.h"

using namespace illum;
namespace fs = std::filesystem;

namespace {

std::string dir() {
  const std::string d = std::string(ILLUM_TEST_TMP) + "/output_file";
  fs::create_directories(d);
  return d;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int entries(const std::string& d) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(d)) (void)e, ++n;
  return n;
}

}  // namespace

TEST(OutputFile, NothingHasTheNameUntilCommit) {
  const std::string d = dir() + "/invisible";
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string path = d + "/out.bin";
  {
    OutputFile out(path);
    out.write("abc", 3);
    EXPECT_FALSE(fs::exists(path));
    EXPECT_EQ(entries(d), 0) << "an O_TMPFILE output has no name while it is written";
    out.commit();
  }
  EXPECT_EQ(slurp(path), "abc");
  EXPECT_EQ(entries(d), 1);
}

TEST(OutputFile, AnAbandonedWriteKeepsTheOldFile) {
  const std::string path = dir() + "/keep.bin";
  writeFileAtomically(path, "old");
  {
    OutputFile out(path);
    out.write("new bytes", 9);
  }  // no commit: as when an exception leaves the scope
  EXPECT_EQ(slurp(path), "old");
  OutputFile out(path);
  out.write("new", 3);
  out.commit();
  EXPECT_EQ(slurp(path), "new");
  for (const auto& e : fs::directory_iterator(dir()))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(OutputFile, AFileSizeLimitGivesAMessageAndKeepsTheOldFile) {
  const std::string path = dir() + "/limited.bin";
  writeFileAtomically(path, "old");
  // A child process, so that the limit and SIGXFSZ stay there.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{1000, 1000};
    setrlimit(RLIMIT_FSIZE, &lim);
    try {
      writeFileAtomically(path, std::string(5000, 'x'));
      _exit(2);
    } catch (const InputError& e) {
      const std::string m = e.what();
      _exit(m == path + ": cannot write file: File too large" ? 0 : 3);
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: no error, 3: another message";
  EXPECT_EQ(slurp(path), "old");
}

TEST(OutputFile, MessagesNameThePathAndTheReason) {
  try {
    OutputFile out(dir() + "/no/such/folder/x.png");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir() + "/no/such/folder/x.png: cannot write file: No such file or directory");
  }
  try {
    OutputFile out(dir());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir() + ": cannot write file: it is a folder");
  }
}

TEST(OutputFile, ANonRegularTargetIsWrittenInto) {
  // /dev/null stays a device: the bytes go into it, nothing replaces it.
  OutputFile out("/dev/null");
  out.write("x", 1);
  out.commit();
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(OutputFile, SameFileSeesThroughLinks) {
  const std::string a = dir() + "/a.json", b = dir() + "/b.json", link = dir() + "/link.json";
  writeFileAtomically(a, "{}");
  writeFileAtomically(b, "{}");
  fs::remove(link);
  fs::create_symlink(a, link);
  EXPECT_TRUE(sameFile(a, link));
  EXPECT_TRUE(sameFile(dir() + "/./a.json", a));
  EXPECT_FALSE(sameFile(a, b));
  EXPECT_FALSE(sameFile(a, dir() + "/missing.png"));
}

TEST(PngEncoder, RowsGivenInAnyBandsGiveTheSamePicture) {
  Image8 img;
  img.width = 37;
  img.height = 211;  // several of the encoder's 64-row bands, and a partial one
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  for (std::size_t i = 0; i < img.rgb.size(); ++i)
    img.rgb[i] = static_cast<std::uint8_t>((i * 7919) >> 3);
  const std::string whole = encodePng(img.rgb.data(), img.width, img.height);
  for (int step : {1, 5, 64, 100}) {
    std::string png;
    PngEncoder enc(img.width, img.height,
                   [&png](const char* d, std::size_t n) { png.append(d, n); });
    for (int y = 0; y < img.height; y += step)
      enc.addRows(img.rgb.data() + static_cast<std::size_t>(y) * img.width * 3,
                  std::min(step, img.height - y));
    enc.finish();
    const std::string path = dir() + "/bands.png";
    writeFileAtomically(path, png);
    const Image8 back = readImage8(path);
    ASSERT_EQ(back.width, img.width);
    ASSERT_EQ(back.height, img.height);
    EXPECT_EQ(back.rgb, img.rgb) << "bands of " << step << " rows";
  }
  EXPECT_GT(whole.size(), 8u);
}

TEST(RenderBands, BandsGiveThePixelsOfTheWholePicture) {
  // Overlays too: lines along rows and columns crossing the bands, points on their edges,
  // depth-tested against the sphere.
  const Scene scene = parseScene(R"({"raytrace": {"shadows": true},
    "objects": [{"shape": "sphere", "material": {"reflection": 0.3}},
                {"shape": "plane", "center": [0, 0, -1], "material": {"color": [0.2, 0.6, 0.2]}}],
    "overlays": [{"type": "axes", "length": 2}, {"type": "line", "from": [-3, 3, 0], "to": [3, -3, 2]},
                 {"type": "arrow", "from": [0, 0, -1], "to": [0, 0, 3]},
                 {"type": "point", "position": [0.3, -0.2, 1.1]}, {"type": "point", "position": [1, 1, -1]}]})");
  RenderOptions o(67, 53);
  const Image whole = render(scene, o);
  Image joined(67, 53);
  int calls = 0, next = 0;
  renderBands(scene, o, 16, [&](Image& band, int y0) {
    EXPECT_EQ(y0, next);
    EXPECT_EQ(band.width, 67);
    for (int y = 0; y < band.height; ++y)
      for (int x = 0; x < band.width; ++x) joined.at(x, y0 + y) = band.at(x, y);
    next += band.height;
    ++calls;
  });
  EXPECT_EQ(calls, 4);  // 16 + 16 + 16 + 5 rows
  EXPECT_EQ(next, 53);
  for (std::size_t i = 0; i < whole.pixels.size(); ++i)
    ASSERT_EQ(whole.pixels[i], joined.pixels[i]) << i;
}

TEST(RenderPng, TheStreamedFileHoldsThePixelsOfRender) {
  const Scene scene = parseScene(R"({"objects": [{"shape": "sphere"}]})");
  RenderOptions o(2000, 2200);  // bands of 2096 rows: two bands
  const std::string path = dir() + "/streamed.png";
  renderPng(scene, o, path);
  const Image8 file = readImage8(path), direct = to8bit(render(scene, o));
  ASSERT_EQ(file.width, 2000);
  ASSERT_EQ(file.height, 2200);
  EXPECT_EQ(file.rgb, direct.rgb);
}
