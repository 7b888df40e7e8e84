// illum's numeric range (docs/scene-format.md, "Numbers"): both sides of every limit. Inside,
// the scene is read (and renders, see RobustRender); outside, a located message.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "illum/cpu/render.h"
#include "illum/error.h"
#include "illum/io/scene_files.h"
#include "illum/scene_file.h"

using namespace illum;

namespace {

// The message of parsing `text`, or "" when it parses.
std::string messageOf(const std::string& text, const std::string& dir = ".") {
  try {
    parseScene(text, "s.json", dir, illum::fileAssets());
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

#define EXPECT_ACCEPTED(text) EXPECT_EQ(messageOf(text), "") << (text)
#define EXPECT_REFUSED(text, part)                                               \
  do {                                                                           \
    const std::string m_ = messageOf(text);                                      \
    EXPECT_NE(m_.find(part), std::string::npos) << (text) << "\n  gave: " << m_; \
    EXPECT_EQ(m_.rfind("s.json:1:", 0), 0u) << "located: " << m_;                \
  } while (0)

}  // namespace

TEST(NumericRange, Coordinates) {
  EXPECT_ACCEPTED(R"({"camera": {"position": [1e6, 0, 0]}})");
  EXPECT_REFUSED(
      R"({"camera": {"position": [1.5e6, 0, 0]}})",
      "\"position[0]\" must be in [-1e+06,1e+06] (illum's range of coordinates), got 1500000");
  EXPECT_REFUSED(R"({"camera": {"position": [1e19, 0, 0]}})", "got 1e+19");
  EXPECT_ACCEPTED(R"({"camera": {"target": [-1e6, 0, 1]}})");
  EXPECT_REFUSED(R"({"camera": {"target": [-3e38, 0, 1]}})", "\"target[0]\" must be in");
  EXPECT_ACCEPTED(R"({"lights": [{"position": [0, 0, -1e6]}]})");
  EXPECT_REFUSED(R"({"lights": [{"position": [0, 0, -1e20]}]})", "\"position[2]\"");
  EXPECT_REFUSED(R"({"overlays": [{"type": "point", "position": [1e9, 0, 0]}]})",
                 "\"position[0]\"");
  EXPECT_REFUSED(R"({"overlays": [{"type": "arrow", "from": [0, -3e38, 0], "to": [0, 0, 1]}]})",
                 "\"from[1]\"");
  EXPECT_REFUSED(R"({"objects": [{"shape": "cube", "transform": {"translate": [2e6, 0, 0]}}]})",
                 "\"translate[0]\"");
  // The spherical camera's position counts too.
  EXPECT_ACCEPTED(R"({"camera": {"dist": 1e6}})");
  EXPECT_REFUSED(R"({"camera": {"target": [1e6, 0, 0], "theta": 0, "phi": 0, "dist": 10}})",
                 "lies outside illum's range");
}

TEST(NumericRange, ObjectsInWorldSpace) {
  EXPECT_ACCEPTED(R"({"objects": [{"shape": "sphere", "center": [999990, 0, 0], "radius": 10}]})");
  EXPECT_REFUSED(R"({"objects": [{"shape": "sphere", "center": [999995, 0, 0], "radius": 10}]})",
                 "the object reaches 1e+06 in world space");
  // A chain of transform steps can carry an object beyond the range, step by step.
  EXPECT_REFUSED(
      R"({"objects": [{"shape": "cube", "transform": [{"translate": [9e5, 0, 0]}, {"translate": [9e5, 0, 0]}]}]})",
      "in world space");
  EXPECT_ACCEPTED(R"({"objects": [{"shape": "cube", "transform": {"scale": 1e-6}}]})");
  EXPECT_REFUSED(R"({"objects": [{"shape": "cube", "transform": {"scale": 1e-7}}]})",
                 "\"scale\" factors must be within [1e-06, 1e+06]");
  EXPECT_REFUSED(
      R"({"objects": [{"shape": "cube", "transform": [{"scale": 1e-4}, {"scale": 1e-4}]}]})",
      "placement scales an axis by 1e-08");
  EXPECT_REFUSED(
      R"({"objects": [{"shape": "sphere", "radius": 1e-3, "transform": {"scale": 1e-4}}]})",
      "is 2e-07 across in world space");
  // Flattened by a singular-looking matrix (each axis long enough, but all in one plane).
  EXPECT_REFUSED(
      R"({"objects": [{"shape": "cube", "transform": {"matrix": [1,1,0,0, 0,1e-9,0,0, 0,0,1,0, 0,0,0,1]}}]})",
      "flattens it");
  EXPECT_ACCEPTED(
      R"({"objects": [{"shape": "cube", "transform": {"matrix": [1,0,0,0, 0,1e-3,0,0, 0,0,1,0, 0,0,0,1]}}]})");
}

TEST(NumericRange, Lengths) {
  for (const char* key : {"radius", "size", "height", "major"}) {
    const std::string shape = std::string(key) == "size"    ? "cube"
                              : std::string(key) == "major" ? "torus"
                                                            : "cylinder";
    const std::string extra = shape == "torus" ? ", \"minor\": 1e-6" : "";
    EXPECT_ACCEPTED(R"({"objects": [{"shape": ")" + shape + "\", \"" + key + "\": 1e6" + extra +
                    "}]}");
    EXPECT_REFUSED(R"({"objects": [{"shape": ")" + shape + "\", \"" + key + "\": 2e6}]}",
                   std::string("\"") + key +
                       "\" must be in [1e-06,1e+06] (illum's range of lengths), got 2e+06");
    EXPECT_REFUSED(R"({"objects": [{"shape": ")" + shape + "\", \"" + key + "\": 1e-30}]}",
                   "got 1e-30");
  }
  EXPECT_ACCEPTED(
      R"({"objects": [{"shape": "sphere", "radius": 1e-6}, {"shape": "sphere", "radius": 1e-6}]})");
  EXPECT_REFUSED(R"({"objects": [{"shape": "sphere", "radius": 5e-7}]})", "got 5e-07");
  EXPECT_ACCEPTED(R"({"camera": {"near": 1e-6}})");
  EXPECT_REFUSED(R"({"camera": {"near": 1e-38}})", "\"near\" must be in [1e-06,1e+06]");
  EXPECT_ACCEPTED(R"({"camera": {"far": 1e30}})");
  EXPECT_REFUSED(R"({"camera": {"far": 3e38}})", "\"far\" must be in [-1e+30,1e+30]");
  EXPECT_ACCEPTED(R"({"overlays": [{"type": "axes", "length": 1e6}]})");
  EXPECT_REFUSED(R"({"overlays": [{"type": "axes", "length": 3e38}]})", "\"length\" must be in");
}

TEST(NumericRange, AnglesLightsAndMaterials) {
  EXPECT_ACCEPTED(R"({"camera": {"fovy": 0.001}})");
  EXPECT_ACCEPTED(R"({"camera": {"fovy": 179}})");
  EXPECT_REFUSED(R"({"camera": {"fovy": 1e-30}})", "\"fovy\" must be in [0.001,179] degrees");
  EXPECT_REFUSED(R"({"camera": {"fovy": 179.5}})", "got 179.5");
  EXPECT_ACCEPTED(R"({"camera": {"theta": 3e38, "phi": -3e38}})");  // any finite angle
  EXPECT_ACCEPTED(R"({"camera": {"up": [1e-45, 0, 1e-45]}})");      // normalised in double
  EXPECT_ACCEPTED(R"({"lights": [{"diffuse": [1e6, 0, 0]}]})");
  EXPECT_REFUSED(R"({"lights": [{"diffuse": [2e6, 0, 0]}]})", "(illum's range of light values)");
  EXPECT_REFUSED(R"({"lights": [{"diffuse": [1e6, 0, 0], "intensity": 2}]})",
                 "\"intensity\" 2 makes a light colour channel exceed 1e6");
  EXPECT_REFUSED(R"({"lights": [{"intensity": 3e38}]})", "\"intensity\" must be in [0,1e+06]");
  EXPECT_ACCEPTED(R"({"lights": [{"radius": 1e6}]})");
  EXPECT_REFUSED(R"({"lights": [{"radius": 1e20}]})", "\"radius\" must be in [0,1e+06]");
  EXPECT_ACCEPTED(
      R"({"objects": [{"shape": "sphere", "material": {"ior": 0.01}}, {"shape": "sphere", "material": {"ior": 100}}]})");
  EXPECT_REFUSED(R"({"objects": [{"shape": "sphere", "material": {"ior": 3e38}}]})",
                 "\"ior\" must be in [0.01,100]");
  EXPECT_REFUSED(
      R"({"objects": [{"shape": "sphere", "material": {"bump": {"waves": 4, "scale": 1e20}}}]})",
      "\"scale\" must be in [-1e+06,1e+06]");
  EXPECT_REFUSED(
      R"({"objects": [{"shape": "sphere", "material": {"texture": {"checker": {"scale": 3e38}}}}]})",
      "\"scale\" must be in [1e-06,1e+06]");
}

TEST(NumericRange, TheSceneTriangleBudget) {
  EXPECT_ACCEPTED(R"({"objects": [{"shape": "sphere", "resolution": 8}]})");
  // Two spheres of resolution 4096 would be about 33.6 million triangles: refused at the
  // second one's "resolution", before anything is tessellated.
  const std::string two =
      R"({"objects": [{"shape": "sphere", "resolution": 4096}, {"shape": "sphere", "resolution": 4096}]})";
  const std::string m = messageOf(two);
  EXPECT_EQ(m.rfind("s.json:1:89: the scene would have 33570816 triangles", 0), 0u) << m;
  EXPECT_NE(m.find("more than illum's limit of 20000000"), std::string::npos) << m;
}

TEST(NumericRange, MeshFilesAreInTheRangeToo) {
  const std::string dir = std::string(ILLUM_TEST_TMP) + "/numeric_range";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/far.obj") << "v 0 0 0\nv 2e6 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir + "/near.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_NE(messageOf(R"({"objects": [{"shape": "mesh", "file": "far.obj"}]})", dir)
                .find("reaches 2e+06 in world space"),
            std::string::npos);
  EXPECT_EQ(messageOf(R"({"objects": [{"shape": "mesh", "file": "near.obj"}]})", dir), "");
}

TEST(NumericRange, ScenesAtTheEdgesRenderLikeTheUnitScene) {
  // The same picture at scale 1 and scaled down by 1e-5 (camera, sphere, near and far): the
  // course model has no distance in it, so the pixels agree (within 1/255 on 99.9 %).
  const Scene unit = parseScene(R"({"camera": {"position": [5,5,5], "near": 1, "far": 100},
      "lights": [{"position": [5,4,6]}], "objects": [{"shape": "sphere"}]})");
  const Scene tiny =
      parseScene(R"({"camera": {"position": [5e-5,5e-5,5e-5], "near": 1e-5, "far": 1e-3},
      "lights": [{"position": [5e-5,4e-5,6e-5]}], "objects": [{"shape": "sphere", "radius": 1e-5}]})");
  const Image8 a = to8bit(render(unit, RenderOptions(80, 60))),
               b = to8bit(render(tiny, RenderOptions(80, 60)));
  int off = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) off += std::abs(a.rgb[i] - b.rgb[i]) > 1;
  EXPECT_LE(off, static_cast<int>(a.rgb.size() / 1000))
      << off << " channels differ by more than 1/255";
}
