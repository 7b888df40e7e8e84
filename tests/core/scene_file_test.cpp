// The scene format (docs/scene-format.md): every key gives the expected struct values,
// missing keys give the defaults, and every error names the exact line:column.

#include "illum/scene_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec4.hpp>
#include <string>

#include "illum/error.h"
#include "illum/io/scene_files.h"
#include "illum/primitives.h"
#include "illum/transform.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

const float kPi = 3.14159265358979323846f;

std::string tmpDir() {
  const fs::path dir = fs::path(ILLUM_TEST_TMP) / "scene_file";
  fs::create_directories(dir);
  return dir.string();
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string errorOf(const std::string& text, const std::string& baseDir = ".") {
  try {
    parseScene(text, "s.json", baseDir, fileAssets());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Parsing fails at line:col with a one-line message containing `part`.
#define EXPECT_SCENE_ERROR(text, line, col, part)                                                \
  do {                                                                                           \
    const std::string msg_ = errorOf(text);                                                      \
    const std::string prefix_ =                                                                  \
        "s.json:" + std::to_string(line) + ":" + std::to_string(col) + ": ";                     \
    EXPECT_EQ(msg_.rfind(prefix_, 0), 0u) << "expected at " << prefix_ << "\nmessage: " << msg_; \
    EXPECT_NE(msg_.find(part), std::string::npos) << "message: " << msg_;                        \
    EXPECT_EQ(msg_.find('\n'), std::string::npos) << "message: " << msg_;                        \
  } while (0)

void expectVec(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

void expectMat(const glm::mat4& a, const glm::mat4& b, float eps = 1e-5f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], eps) << "column " << c << " row " << r;
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

// The only object of a scene with one object.
Object only(const std::string& objectJson) {
  const Scene s = parseScene("{\"objects\": [" + objectJson + "]}");
  EXPECT_EQ(s.objects.size(), 1u);
  return s.objects.at(0);
}

// --- defaults and model.md §8 ------------------------------------------------------------------

TEST(SceneFile, EmptySceneHasTheDefaults) {
  const Scene s = parseScene("{}");
  expectVec(s.camera.position, glm::vec3(5, 5, 5));
  expectVec(s.camera.target, glm::vec3(0));
  expectVec(s.camera.up, glm::vec3(0, 0, 1));
  EXPECT_EQ(s.camera.fovy, 40.0f);
  EXPECT_EQ(s.camera.near, 1.0f);
  EXPECT_EQ(s.camera.far, 100.0f);
  ASSERT_EQ(s.lights.size(), 1u);
  expectVec(s.lights[0].position, glm::vec3(5, 5, 5));
  expectVec(s.lights[0].ambient, glm::vec3(1));
  expectVec(s.lights[0].diffuse, glm::vec3(1));
  expectVec(s.lights[0].specular, glm::vec3(1));
  EXPECT_EQ(s.model, Model::Course);
  expectVec(s.background, glm::vec3(0));
  expectVec(s.ambient, glm::vec3(1));
  EXPECT_TRUE(s.objects.empty());
  EXPECT_FALSE(s.raytrace.shadows);
  EXPECT_EQ(s.raytrace.depth, 5);
  EXPECT_EQ(s.raytrace.samples, 1);
}

TEST(SceneFile, SpecExample) {
  const Scene s = parseScene(R"({
  "camera":  {"position": [5,5,5], "target": [0,0,0], "fovy": 40, "near": 1, "far": 100},
  "lights":  [{"position": [5,5,5], "ambient": [1,1,1], "diffuse": [1,1,1], "specular": [1,1,1]}],
  "model":   "course",
  "background": [0,0,0],
  "objects": [
    {"shape": "sphere", "center": [0,0,0], "radius": 1,
     "material": {"color": [1,0,0], "ambi": 0.1, "diff": 0.5, "spec": 0.5, "shine": 0.8, "alpha": 0}}
  ]
})");
  expectVec(s.camera.position, glm::vec3(5, 5, 5));
  ASSERT_EQ(s.lights.size(), 1u);
  ASSERT_EQ(s.objects.size(), 1u);
  const Object& o = s.objects[0];
  EXPECT_EQ(o.kind, Object::Kind::Sphere);
  expectMat(o.worldFromObject, glm::mat4(1.0f));
  expectVec(o.material.color, glm::vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(o.material.ambi, 0.1f);
  EXPECT_FLOAT_EQ(o.material.diff, 0.5f);
  EXPECT_FLOAT_EQ(o.material.spec, 0.5f);
  EXPECT_FLOAT_EQ(o.material.shine, 0.8f);
  EXPECT_FLOAT_EQ(o.material.alpha, 0.0f);
}

TEST(SceneFile, ExampleScenesLoad) {
  for (const char* name : {"sphere.json", "primitives.json", "two-lights.json"}) {
    const std::string path = std::string(ILLUM_SOURCE_DIR) + "/scenes/" + name;
    EXPECT_NO_THROW(loadScene(path)) << path;
  }
  // scenes/sphere.json is exactly model.md §8's example: the defaults.
  const Scene s = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/sphere.json");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].kind, Object::Kind::Sphere);
}

// --- top level -----------------------------------------------------------------------------

TEST(SceneFile, Models) {
  EXPECT_EQ(parseScene(R"({"model": "course"})").model, Model::Course);
  EXPECT_EQ(parseScene(R"({"model": "opengl"})").model, Model::OpenGL);
  EXPECT_EQ(parseScene(R"({"model": "phong"})").model, Model::Phong);
  EXPECT_EQ(parseScene(R"({"model": "blinn-phong"})").model, Model::BlinnPhong);
}

TEST(SceneFile, BackgroundAndAmbient) {
  const Scene s = parseScene(R"({"background": [0.1, 0.2, 0.3], "ambient": [0.5, 0.25, 2]})");
  expectVec(s.background, glm::vec3(0.1f, 0.2f, 0.3f));
  expectVec(s.ambient, glm::vec3(0.5f, 0.25f, 2.0f));
}

TEST(SceneFile, Raytrace) {
  const Scene s = parseScene(R"({"raytrace": {"shadows": true, "depth": 0, "samples": 16}})");
  EXPECT_TRUE(s.raytrace.shadows);
  EXPECT_EQ(s.raytrace.depth, 0);
  EXPECT_EQ(s.raytrace.samples, 16);
  EXPECT_EQ(parseScene(R"({"raytrace": {"depth": 3.0}})").raytrace.depth, 3);
}

TEST(SceneFile, SchemaAndCommentsAreIgnored) {
  const Scene s = parseScene(R"({"$schema": "x", "comment": "top",
    "camera": {"comment": "c", "fovy": 30},
    "objects": [{"comment": "o", "shape": "sphere", "material": {"comment": "m"}}]})");
  EXPECT_EQ(s.camera.fovy, 30.0f);
  EXPECT_EQ(s.objects.size(), 1u);
}

// --- camera --------------------------------------------------------------------------------

TEST(SceneFile, CameraCartesian) {
  const Scene s = parseScene(
      R"({"camera": {"position": [1,2,3], "target": [0,1,0], "up": [0,1,0], "fovy": 60, "near": 0.5, "far": 50}})");
  expectVec(s.camera.position, glm::vec3(1, 2, 3));
  expectVec(s.camera.target, glm::vec3(0, 1, 0));
  expectVec(s.camera.up, glm::vec3(0, 1, 0));
  EXPECT_EQ(s.camera.fovy, 60.0f);
  EXPECT_EQ(s.camera.near, 0.5f);
  EXPECT_EQ(s.camera.far, 50.0f);
}

TEST(SceneFile, CameraSpherical) {
  const Scene s = parseScene(R"({"camera": {"theta": 0, "phi": 0, "dist": 3, "target": [1,0,0]}})");
  expectVec(s.camera.position, glm::vec3(4, 0, 0));
  expectVec(s.camera.target, glm::vec3(1, 0, 0));

  const Scene t = parseScene(R"({"camera": {"theta": 1.5707963, "phi": 0.5, "dist": 2}})");
  expectVec(t.camera.position, glm::vec3(0.0f, 2.0f * std::cos(0.5f), 2.0f * std::sin(0.5f)));

  // Missing spherical keys take model.md §4's values: only dist given, same direction as (5,5,5).
  const Scene u = parseScene(R"({"camera": {"dist": 1.7320508}})");
  expectVec(u.camera.position, glm::vec3(1, 1, 1));
  const Scene w = parseScene(R"({"camera": {"theta": 0.7853982}})");
  expectVec(w.camera.position, glm::vec3(5, 5, 5), 1e-4f);

  // Keeps fovy/near/far given beside the spherical keys.
  const Scene f =
      parseScene(R"({"camera": {"theta": 0, "phi": 0.3, "dist": 4, "fovy": 25, "far": 9}})");
  EXPECT_EQ(f.camera.fovy, 25.0f);
  EXPECT_EQ(f.camera.far, 9.0f);
}

// --- lights --------------------------------------------------------------------------------

TEST(SceneFile, Lights) {
  EXPECT_TRUE(parseScene(R"({"lights": []})").lights.empty());
  const Scene s = parseScene(R"({"lights": [
    {"position": [1,2,3], "ambient": [0.1,0.2,0.3], "diffuse": [0.4,0.5,0.6], "specular": [0.7,0.8,0.9]},
    {"position": [-1,0,0], "diffuse": [1,0.5,0], "intensity": 0.5},
    {}
  ]})");
  ASSERT_EQ(s.lights.size(), 3u);
  expectVec(s.lights[0].position, glm::vec3(1, 2, 3));
  expectVec(s.lights[0].ambient, glm::vec3(0.1f, 0.2f, 0.3f));
  expectVec(s.lights[0].diffuse, glm::vec3(0.4f, 0.5f, 0.6f));
  expectVec(s.lights[0].specular, glm::vec3(0.7f, 0.8f, 0.9f));
  // intensity multiplies the three colours
  expectVec(s.lights[1].ambient, glm::vec3(0.5f));
  expectVec(s.lights[1].diffuse, glm::vec3(0.5f, 0.25f, 0.0f));
  expectVec(s.lights[1].specular, glm::vec3(0.5f));
  expectVec(s.lights[2].position, glm::vec3(5, 5, 5));
  expectVec(s.lights[2].diffuse, glm::vec3(1));
  const Scene bright = parseScene(R"({"lights": [{"intensity": 2}]})");
  expectVec(bright.lights[0].specular, glm::vec3(2));
}

// --- materials -----------------------------------------------------------------------------

TEST(SceneFile, Material) {
  const Object o = only(R"({"shape": "sphere", "material": {"color": [0.2, 0.4, 0.6], "ambi": 0.3,
      "diff": 0.7, "spec": 0.9, "shine": 0.99, "alpha": 0.25, "reflection": 0.5,
      "transparency": 0.4, "ior": 1.5}})");
  expectVec(o.material.color, glm::vec3(0.2f, 0.4f, 0.6f));
  EXPECT_FLOAT_EQ(o.material.ambi, 0.3f);
  EXPECT_FLOAT_EQ(o.material.diff, 0.7f);
  EXPECT_FLOAT_EQ(o.material.spec, 0.9f);
  EXPECT_FLOAT_EQ(o.material.shine, 0.99f);
  EXPECT_FLOAT_EQ(o.material.alpha, 0.25f);
  EXPECT_FLOAT_EQ(o.material.reflection, 0.5f);
  EXPECT_FLOAT_EQ(o.material.transparency, 0.4f);
  EXPECT_FLOAT_EQ(o.material.ior, 1.5f);

  const Object d = only(R"({"shape": "sphere"})");
  const Material def;
  expectVec(d.material.color, def.color);
  EXPECT_EQ(d.material.ambi, def.ambi);
  EXPECT_EQ(d.material.shine, def.shine);
  EXPECT_EQ(d.material.ior, def.ior);
  EXPECT_EQ(d.name, "sphere");
  EXPECT_EQ(only(R"({"shape": "sphere", "name": "ball"})").name, "ball");
}

// --- shapes --------------------------------------------------------------------------------

void expectSameMesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangleCount(), b.triangleCount());
  for (std::size_t i = 0; i < a.positions.size(); ++i) expectVec(a.positions[i], b.positions[i]);
}

TEST(SceneFile, ExactSphere) {
  const Object o = only(R"({"shape": "sphere", "center": [1,2,3], "radius": 2})");
  EXPECT_EQ(o.kind, Object::Kind::Sphere);
  expectMat(o.worldFromObject, translation(glm::vec3(1, 2, 3)) * scaling(glm::vec3(2)));
  expectVec(apply(o.worldFromObject, glm::vec3(1, 0, 0)), glm::vec3(3, 2, 3));
}

TEST(SceneFile, TessellatedSphere) {
  const Object o = only(R"({"shape": "sphere", "center": [1,2,3], "radius": 2, "resolution": 8})");
  EXPECT_EQ(o.kind, Object::Kind::Mesh);
  expectSameMesh(o.mesh, makeSphere(2.0f, 8));
  expectMat(o.worldFromObject, translation(glm::vec3(1, 2, 3)));
}

TEST(SceneFile, GeneratedShapes) {
  struct Case {
    const char* json;
    Mesh expected;
  };
  const Case cases[] = {
      {R"({"shape": "cube", "center": [1,0,0], "size": 2, "resolution": 2})", makeCube(2, 2)},
      {R"({"shape": "cube", "center": [1,0,0]})", makeCube(1, 1)},
      {R"({"shape": "cylinder", "center": [1,0,0], "radius": 0.5, "height": 3, "resolution": 12})",
       makeCylinder(0.5f, 3, 12)},
      {R"({"shape": "cylinder", "center": [1,0,0]})", makeCylinder(1, 2, 32)},
      {R"({"shape": "cone", "center": [1,0,0], "radius": 0.5, "height": 3, "resolution": 12})",
       makeCone(0.5f, 3, 12)},
      {R"({"shape": "cone", "center": [1,0,0]})", makeCone(1, 2, 32)},
      {R"({"shape": "torus", "center": [1,0,0], "major": 2, "minor": 0.5, "resolution": 10})",
       makeTorus(2, 0.5f, 10)},
      {R"({"shape": "torus", "center": [1,0,0]})", makeTorus(1, 0.25f, 32)},
      {R"({"shape": "plane", "center": [1,0,0], "size": 4, "resolution": 3})", makePlane(4, 3)},
      {R"({"shape": "plane", "center": [1,0,0]})", makePlane(10, 1)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.json);
    const Object o = only(c.json);
    EXPECT_EQ(o.kind, Object::Kind::Mesh);
    expectSameMesh(o.mesh, c.expected);
    expectMat(o.worldFromObject, translation(glm::vec3(1, 0, 0)));
  }
}

TEST(SceneFile, MeshFileRelativeToBaseDir) {
  const std::string dir = tmpDir();
  writeFile(dir + "/quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const Scene s = parseScene(R"({"objects": [{"shape": "mesh", "file": "quad.obj",
      "transform": {"translate": [0,0,1]}}]})",
                             "s.json", dir, fileAssets());
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].kind, Object::Kind::Mesh);
  EXPECT_EQ(s.objects[0].mesh.triangleCount(), 2u);
  expectMat(s.objects[0].worldFromObject, translation(glm::vec3(0, 0, 1)));
  // An absolute path works from any base directory.
  const Scene a =
      parseScene("{\"objects\": [{\"shape\": \"mesh\", \"file\": \"" + dir + "/quad.obj\"}]}",
                 "s.json", "/nonexistent", fileAssets());
  EXPECT_EQ(a.objects[0].mesh.triangleCount(), 2u);
}

TEST(SceneFile, LoadSceneReadsMeshesBesideTheFile) {
  const std::string dir = tmpDir() + "/sub";
  fs::create_directories(dir);
  writeFile(dir + "/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  writeFile(dir + "/scene.json", R"({"objects": [{"shape": "mesh", "file": "tri.obj"}]})");
  const Scene s = loadScene(dir + "/scene.json");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].mesh.triangleCount(), 1u);
  EXPECT_EQ(s.objects[0].name, "mesh");
}

// --- transforms ----------------------------------------------------------------------------

TEST(SceneFile, TransformObjectIsTRS) {
  const Object o = only(R"({"shape": "cube", "transform":
      {"translate": [1,2,3], "rotate": {"angle": 90, "axis": [0,0,1]}, "scale": 2}})");
  const glm::mat4 expected =
      translation(glm::vec3(1, 2, 3)) * rotation(90.0f, glm::vec3(0, 0, 1)) * scaling(glm::vec3(2));
  expectMat(o.worldFromObject, expected);
  // (1,0,0) -> scale (2,0,0) -> rotate (0,2,0) -> translate (1,4,3)
  expectVec(apply(o.worldFromObject, glm::vec3(1, 0, 0)), glm::vec3(1, 4, 3));
}

TEST(SceneFile, TransformArrayAppliesInOrder) {
  const Object a = only(R"({"shape": "cube", "transform":
      [{"scale": 2}, {"rotate": [90, 0, 0, 1]}, {"translate": [1,2,3]}]})");
  expectVec(apply(a.worldFromObject, glm::vec3(1, 0, 0)), glm::vec3(1, 4, 3));
  const Object b = only(R"({"shape": "cube", "transform":
      [{"translate": [1,0,0]}, {"rotate": [90, 0, 0, 1]}]})");
  expectVec(apply(b.worldFromObject, glm::vec3(0, 0, 0)), glm::vec3(0, 1, 0));
  const Object e = only(R"({"shape": "cube", "transform": []})");
  expectMat(e.worldFromObject, glm::mat4(1.0f));
}

TEST(SceneFile, TransformDetails) {
  // Non-uniform scale, axis normalised, default axis +Z.
  const Object s = only(R"({"shape": "cube", "transform": {"scale": [1,2,3]}})");
  expectVec(apply(s.worldFromObject, glm::vec3(1, 1, 1)), glm::vec3(1, 2, 3));
  const Object r =
      only(R"({"shape": "cube", "transform": {"rotate": {"angle": 90, "axis": [2,0,0]}}})");
  expectVec(apply(r.worldFromObject, glm::vec3(0, 1, 0)), glm::vec3(0, 0, 1));
  const Object z = only(R"({"shape": "cube", "transform": {"rotate": {"angle": 180}}})");
  expectVec(apply(z.worldFromObject, glm::vec3(1, 0, 0)), glm::vec3(-1, 0, 0));
  // Row-major matrix as written.
  const Object m = only(R"({"shape": "cube", "transform": {"matrix":
      [0,-1,0,5,  1,0,0,6,  0,0,1,7,  0,0,0,1]}})");
  expectVec(apply(m.worldFromObject, glm::vec3(0, 0, 0)), glm::vec3(5, 6, 7));
  expectVec(apply(m.worldFromObject, glm::vec3(1, 0, 0)), glm::vec3(5, 7, 7));
  // The transform comes after the shape's own centre (and radius for exact spheres).
  const Object sp = only(R"({"shape": "sphere", "center": [1,0,0], "radius": 2,
      "transform": {"rotate": [90, 0, 0, 1]}})");
  expectMat(sp.worldFromObject, rotation(90.0f, glm::vec3(0, 0, 1)) *
                                    translation(glm::vec3(1, 0, 0)) * scaling(glm::vec3(2)));
  expectVec(apply(sp.worldFromObject, glm::vec3(0)), glm::vec3(0, 1, 0));
}

// --- errors --------------------------------------------------------------------------------

TEST(SceneFileErrors, MalformedJson) {
  EXPECT_SCENE_ERROR("{\n  \"model\": \"course\",\n}", 3, 1, "expected '\"' to start a key");
  EXPECT_SCENE_ERROR("", 1, 1, "expected a JSON value");
  EXPECT_SCENE_ERROR("{\"model\": \"phong\", \"model\": \"opengl\"}", 1, 20,
                     "duplicate key \"model\"");
}

TEST(SceneFileErrors, WrongTypes) {
  EXPECT_SCENE_ERROR("[]", 1, 1, "\"scene\" must be an object, got array");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "radius": "big"}]})", 1, 44,
                     "\"radius\" must be a number, got string");
  EXPECT_SCENE_ERROR(R"({"camera": [5,5,5]})", 1, 12, "\"camera\" must be an object, got array");
  EXPECT_SCENE_ERROR(R"({"lights": {}})", 1, 12, "\"lights\" must be an array, got object");
  EXPECT_SCENE_ERROR(R"({"lights": [3]})", 1, 13, "\"lights[0]\" must be an object, got number");
  EXPECT_SCENE_ERROR(R"({"objects": {}})", 1, 13, "\"objects\" must be an array, got object");
  EXPECT_SCENE_ERROR(R"({"objects": [1]})", 1, 14, "\"objects[0]\" must be an object, got number");
  EXPECT_SCENE_ERROR(R"({"model": 1})", 1, 11, "\"model\" must be a string, got number");
  EXPECT_SCENE_ERROR(R"({"raytrace": {"shadows": 1}})", 1, 26,
                     "\"shadows\" must be true or false, got number");
  EXPECT_SCENE_ERROR(R"({"raytrace": {"depth": "5"}})", 1, 24,
                     "\"depth\" must be an integer, got string");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": 3}]})", 1, 24,
                     "\"shape\" must be a string, got number");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "name": null}]})", 1, 42,
                     "\"name\" must be a string, got null");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "material": []}]})", 1, 46,
                     "\"material\" must be an object");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "transform": 1}]})", 1, 45,
                     "\"transform\" must be an object or an array");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "transform": [1]}]})", 1, 46,
                     "\"transform[0]\" must be an object");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "transform": {"scale": "2"}}]})", 1, 55,
                     "\"scale\" must be a number or an array of 3 numbers, got string");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "transform": {"rotate": 90}}]})", 1, 56,
                     "\"rotate\" must be an object");
  EXPECT_SCENE_ERROR(R"({"comment": 5})", 1, 13, "\"comment\" must be a string, got number");
  EXPECT_SCENE_ERROR(R"({"$schema": 5})", 1, 13, "\"$schema\" must be a string, got number");
  EXPECT_SCENE_ERROR(R"({"background": [0, "1", 0]})", 1, 20,
                     "\"background[1]\" must be a number, got string");
}

TEST(SceneFileErrors, UnknownKeys) {
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "radus": 1}]})", 1, 34,
                     "unknown key \"radus\" in a sphere object; expected one of: shape, name, "
                     "material, transform, center, radius, resolution");
  EXPECT_SCENE_ERROR("{\n  \"camra\": {}\n}", 2, 3,
                     "unknown key \"camra\" in the scene; expected one of: camera,");
  EXPECT_SCENE_ERROR(R"({"camera": {"pos": [1,2,3]}})", 1, 13, "unknown key \"pos\" in \"camera\"");
  EXPECT_SCENE_ERROR(R"({"lights": [{"color": [1,1,1]}]})", 1, 14,
                     "unknown key \"color\" in a light");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "material": {"colour": [1,1,1]}}]})", 1,
                     47, "unknown key \"colour\" in \"material\"");
  EXPECT_SCENE_ERROR(R"({"raytrace": {"shadow": true}})", 1, 15,
                     "unknown key \"shadow\" in \"raytrace\"");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "transform": {"move": [1,2,3]}}]})", 1, 46,
                     "unknown key \"move\" in \"transform\"");
  EXPECT_SCENE_ERROR(
      R"({"objects": [{"shape": "cube", "transform": {"rotate": {"angle": 1, "axs": [1,0,0]}}}]})",
      1, 69, "unknown key \"axs\" in \"rotate\"");
  EXPECT_SCENE_ERROR(R"({"camera": {"posi\ntion": 1}})", 1, 13,
                     "unknown key \"posi\\ntion\" in \"camera\"");
  // Keys of another shape are unknown here.
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "radius": 1}]})", 1, 32,
                     "unknown key \"radius\" in a cube object");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "mesh", "file": "a.obj", "center": [0,0,0]}]})", 1,
                     49, "unknown key \"center\" in a mesh object");
}

TEST(SceneFileErrors, OutOfRange) {
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "material": {"shine": 1.5}}]})", 1, 56,
                     "\"shine\" must be in [0,1], got 1.5");
  for (const char* key : {"ambi", "diff", "spec", "alpha", "reflection", "transparency"}) {
    const std::string text =
        std::string(R"({"objects": [{"shape": "sphere", "material": {")") + key + "\": -0.5}}]}";
    const std::string msg = errorOf(text);
    EXPECT_NE(msg.find(std::string("\"") + key + "\" must be in [0,1], got -0.5"),
              std::string::npos)
        << msg;
  }
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "material": {"color": [1, 2, 0]}}]})", 1,
                     60, "\"color[1]\" must be in [0,1], got 2");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "material": {"ior": 0}}]})", 1, 54,
                     "\"ior\" must be in [0.01,100], got 0");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "radius": 0}]})", 1, 44,
                     "\"radius\" must be in [1e-06,1e+06] (illum's range of lengths), got 0");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "size": -1}]})", 1, 40,
                     "\"size\" must be in [1e-06,1e+06] (illum's range of lengths), got -1");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cylinder", "height": 0}]})", 1, 46,
                     "\"height\" must be in [1e-06,1e+06]");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "torus", "major": 1, "minor": 1}]})", 1, 54,
                     "\"minor\" (1) must be smaller than \"major\" (1)");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "torus", "major": 0.2}]})", 1, 42,
                     "\"minor\" (0.25) must be smaller");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "resolution": 2}]})", 1, 48,
                     "\"resolution\" must be in [3,4096], got 2");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "torus", "resolution": 4097}]})", 1, 47,
                     "\"resolution\" must be in [3,4096], got 4097");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cone", "resolution": 3.5}]})", 1, 46,
                     "\"resolution\" must be an integer, got 3.5");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "plane", "resolution": 0}]})", 1, 47,
                     "\"resolution\" must be in [1,1024], got 0");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "resolution": 5000}]})", 1, 46,
                     "\"resolution\" must be in [1,1024]");
  EXPECT_SCENE_ERROR(R"({"camera": {"fovy": 180}})", 1, 21,
                     "\"fovy\" must be in [0.001,179] degrees, got 180");
  EXPECT_SCENE_ERROR(R"({"camera": {"fovy": 0}})", 1, 21, "\"fovy\" must be in [0.001,179]");
  EXPECT_SCENE_ERROR(R"({"camera": {"near": 0}})", 1, 21,
                     "\"near\" must be in [1e-06,1e+06] (illum's range of lengths), got 0");
  EXPECT_SCENE_ERROR(R"({"camera": {"near": 2, "far": 1}})", 1, 31,
                     "\"far\" (1) must be greater than \"near\" (2)");
  EXPECT_SCENE_ERROR(R"({"camera": {"near": 200}})", 1, 21,
                     "\"far\" (100) must be greater than \"near\" (200)");
  EXPECT_SCENE_ERROR(R"({"camera": {"dist": 0}})", 1, 21,
                     "\"dist\" must be in [1e-06,1e+06] (illum's range of lengths), got 0");
  EXPECT_SCENE_ERROR(R"({"lights": [{"intensity": -1}]})", 1, 27,
                     "\"intensity\" must be in [0,1e+06] (illum's range of light values), got -1");
  EXPECT_SCENE_ERROR(R"({"lights": [{"diffuse": [1, -1, 1]}]})", 1, 29,
                     "\"diffuse[1]\" must be in [0,1e+06] (illum's range of light values), got -1");
  EXPECT_SCENE_ERROR(R"({"background": [0, 0, 1.5]})", 1, 23,
                     "\"background[2]\" must be in [0,1], got 1.5");
  EXPECT_SCENE_ERROR(R"({"ambient": [-1, 0, 0]})", 1, 14,
                     "\"ambient[0]\" must be in [0,1e+06] (illum's range of light values), got -1");
  EXPECT_SCENE_ERROR(R"({"raytrace": {"depth": -1}})", 1, 24,
                     "\"depth\" must be in [0,1000], got -1");
  EXPECT_SCENE_ERROR(R"({"raytrace": {"samples": 0}})", 1, 26,
                     "\"samples\" must be in [1,65536], got 0");
  EXPECT_SCENE_ERROR(R"({"raytrace": {"depth": 2.5}})", 1, 24,
                     "\"depth\" must be an integer, got 2.5");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "transform": {"scale": [1, 0, 1]}}]})", 1,
                     55, "\"scale\" must not be zero");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "transform": {"scale": 0}}]})", 1, 55,
                     "\"scale\" must not be zero");
}

TEST(SceneFileErrors, ArrayLengths) {
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "center": [0, 0]}]})", 1, 44,
                     "\"center\" must be an array of 3 numbers, got an array of 2");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "center": 0}]})", 1, 44,
                     "\"center\" must be an array of 3 numbers, got number");
  EXPECT_SCENE_ERROR(R"({"camera": {"position": [1,2,3,4]}})", 1, 25,
                     "\"position\" must be an array of 3 numbers");
  EXPECT_SCENE_ERROR(R"({"lights": [{"position": []}]})", 1, 26,
                     "\"position\" must be an array of 3 numbers, got an array of 0");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "material": {"color": [1,0]}}]})", 1, 56,
                     "\"color\" must be an array of 3 numbers");
  EXPECT_SCENE_ERROR(
      R"({"objects": [{"shape": "cube", "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0]}}]})",
      1, 56, "\"matrix\" must be an array of 16 numbers, got an array of 12");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "transform": {"rotate": [90, 0, 1]}}]})", 1,
                     56, "[angle, ax, ay, az] of 4 numbers, got an array of 3");
}

TEST(SceneFileErrors, NonFiniteNumbers) {
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "radius": 1e999}]})", 1, 44,
                     "number 1e999 is out of range");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "sphere", "radius": 1e39}]})", 1, 44,
                     "\"radius\" must be a finite number");
  EXPECT_SCENE_ERROR(R"({"camera": {"target": [0, -1e300, 0]}})", 1, 27,
                     "\"target[1]\" must be a finite number");
}

TEST(SceneFileErrors, Names) {
  EXPECT_SCENE_ERROR(
      R"({"model": "gouraud"})", 1, 11,
      "unknown model \"gouraud\"; expected one of: course, opengl, phong, blinn-phong");
  EXPECT_SCENE_ERROR(
      R"({"objects": [{"shape": "box"}]})", 1, 24,
      "unknown shape \"box\"; expected one of: sphere, cube, cylinder, cone, torus, plane, mesh");
  EXPECT_SCENE_ERROR("{\"objects\": [\n  {\"radius\": 1}\n]}", 2, 3,
                     "object has no \"shape\"; expected one of: sphere,");
}

TEST(SceneFileErrors, Camera) {
  EXPECT_SCENE_ERROR(R"({"camera": {"position": [1,2,3], "theta": 1}})", 1, 34,
                     "camera \"theta\" cannot be combined with \"position\"");
  EXPECT_SCENE_ERROR(R"({"camera": {"dist": 2, "position": [1,2,3], "phi": 1}})", 1, 13,
                     "camera \"dist\" cannot be combined with \"position\"");
  EXPECT_SCENE_ERROR(R"({"camera": {"position": [1,1,1], "target": [1,1,1]}})", 1, 25,
                     "camera \"position\" must differ from \"target\"");
  EXPECT_SCENE_ERROR(R"({"camera": {"up": [0,0,0]}})", 1, 19, "\"up\" must not be the zero vector");
  // Looking along "up" is a top view, not an error: the camera falls back to +Y as up.
  EXPECT_NO_THROW(parseScene(R"({"camera": {"up": [1,1,1]}})"));
  EXPECT_NO_THROW(parseScene(R"({"camera": {"position": [0,0,5]}})"));
}

TEST(SceneFileErrors, Transforms) {
  EXPECT_SCENE_ERROR(
      R"({"objects": [{"shape": "cube", "transform": {"scale": 2, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}}]})",
      1, 58, "\"matrix\" cannot be combined with");
  EXPECT_SCENE_ERROR(
      R"({"objects": [{"shape": "cube", "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]}}]})",
      1, 56, "\"matrix\" must be affine: its last row must be 0, 0, 0, 1");
  EXPECT_SCENE_ERROR(
      R"({"objects": [{"shape": "cube", "transform": {"matrix": [1,0,0,0, 0,0,0,0, 0,0,1,0, 0,0,0,1]}}]})",
      1, 56, "\"matrix\" must be invertible");
  EXPECT_SCENE_ERROR(
      R"({"objects": [{"shape": "cube", "transform": [{"scale": 2, "translate": [1,0,0]}]}]})", 1,
      46, "each step of a \"transform\" array must have exactly one of");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "transform": [{}]}]})", 1, 46, "got 0");
  EXPECT_SCENE_ERROR(
      R"({"objects": [{"shape": "cube", "transform": {"rotate": {"axis": [1,0,0]}}}]})", 1, 56,
      "\"rotate\" needs an \"angle\"");
  EXPECT_SCENE_ERROR(
      R"({"objects": [{"shape": "cube", "transform": {"rotate": {"angle": 9, "axis": [0,0,0]}}}]})",
      1, 77, "\"axis\" must not be the zero vector");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "cube", "transform": {"rotate": [9, 0, 0, 0]}}]})",
                     1, 56, "\"rotate\" axis must not be the zero vector");
}

TEST(SceneFileErrors, MeshFiles) {
  const std::string dir = tmpDir();
  const auto at = [&](const std::string& text) { return errorOf(text, dir); };
  std::string msg = at("{\"objects\": [\n  {\"shape\": \"mesh\", \"file\": \"nope.obj\"}\n]}");
  EXPECT_EQ(
      msg,
      "s.json:2:29: cannot load mesh \"nope.obj\": cannot read file: No such file or directory");
  writeFile(dir + "/broken.obj", "this is not\nan obj file\n");
  msg = at(R"({"objects": [{"shape": "mesh", "file": "broken.obj"}]})");
  EXPECT_EQ(msg.rfind("s.json:1:40: cannot load mesh \"broken.obj\": ", 0), 0u) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  writeFile(dir + "/lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  msg = at(R"({"objects": [{"shape": "mesh", "file": "lines.obj"}]})");
  EXPECT_EQ(msg.rfind("s.json:1:40: cannot load mesh \"lines.obj\": ", 0), 0u) << msg;
  EXPECT_NE(msg.find("no triangles"), std::string::npos) << msg;
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "mesh"}]})", 1, 14,
                     "a mesh object needs a \"file\"");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "mesh", "file": ""}]})", 1, 40,
                     "\"file\" must not be empty");
  EXPECT_SCENE_ERROR(R"({"objects": [{"shape": "mesh", "file": 3}]})", 1, 40,
                     "\"file\" must be a string");
}

TEST(SceneFileErrors, LoadScene) {
  const std::string missing = tmpDir() + "/missing.json";
  try {
    loadScene(missing);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot read file: No such file or directory");
  }
  try {
    loadScene(tmpDir());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(tmpDir() + ": not a regular file (a folder)", 0), 0u)
        << e.what();
  }
  // Messages are named by the path as given.
  const std::string bad = tmpDir() + "/bad.json";
  writeFile(bad, "{\n  \"objects\": [{\"shape\": \"sphere\", \"radius\": -1}]\n}\n");
  try {
    loadScene(bad);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        bad + ":2:45: \"radius\" must be in [1e-06,1e+06] (illum's range of lengths), got -1");
  }
}

TEST(SceneFile, Overlays) {
  const Scene s = parseScene(R"({"overlays": [
    {"type": "line", "from": [0,0,0], "to": [1,2,3], "color": [1,0,0]},
    {"type": "arrow", "to": [0,0,2]},
    {"type": "point", "position": [5,5,5], "color": [0,1,0]},
    {"type": "axes", "origin": [1,1,1], "length": 2}]})");
  ASSERT_EQ(s.overlays.size(), 4u);
  EXPECT_EQ(s.overlays[0].kind, OverlayItem::Kind::Line);
  EXPECT_EQ(s.overlays[0].to, glm::vec3(1, 2, 3));
  EXPECT_EQ(s.overlays[0].color, glm::vec3(1, 0, 0));
  EXPECT_EQ(s.overlays[1].kind, OverlayItem::Kind::Arrow);
  EXPECT_EQ(s.overlays[1].from, glm::vec3(0.0f));
  EXPECT_EQ(s.overlays[1].color, glm::vec3(1.0f));
  EXPECT_EQ(s.overlays[2].from, glm::vec3(5.0f));
  EXPECT_EQ(s.overlays[3].length, 2.0f);
  const OverlayGeometry g = overlayGeometry(s.overlays);
  EXPECT_EQ(g.lines.size(), 2u * (1 + 5 + 15));  // a line, an arrow (5 segments), axes (3 arrows)
  EXPECT_EQ(g.points.size(), 1u);
}

TEST(SceneFileErrors, Overlays) {
  EXPECT_SCENE_ERROR(R"({"overlays": [{"type": "circle"}]})", 1, 24,
                     "unknown overlay type \"circle\"");
  EXPECT_SCENE_ERROR(R"({"overlays": [{"type": "line", "from": [0,0,0]}]})", 1, 15, "needs \"to\"");
  EXPECT_SCENE_ERROR(R"({"overlays": [{"from": [0,0,0]}]})", 1, 15, "needs a \"type\"");
  EXPECT_SCENE_ERROR(R"({"overlays": [{"type": "point", "position": [0,0,0], "width": 3}]})", 1, 54,
                     "unknown key \"width\"");
}

}  // namespace
}  // namespace illum

namespace illum {
TEST(SceneFile, RayTracingKeys) {
  const Scene s = parseScene(R"({
    "lights": [{"position": [1,2,3], "radius": 0.5, "samples": 32}],
    "raytrace": {"shadows": true, "depth": 3, "samples": 4, "seed": 7},
    "objects": [{"shape": "sphere", "material": {"reflection": 0.5, "transparency": 0.25, "ior": 1.33, "fresnel": true}}]})");
  EXPECT_FLOAT_EQ(s.lights[0].radius, 0.5f);
  EXPECT_EQ(s.lights[0].samples, 32);
  EXPECT_TRUE(s.raytrace.shadows);
  EXPECT_EQ(s.raytrace.depth, 3);
  EXPECT_EQ(s.raytrace.samples, 4);
  EXPECT_EQ(s.raytrace.seed, 7u);
  const Material& m = s.objects[0].material;
  EXPECT_FLOAT_EQ(m.reflection, 0.5f);
  EXPECT_FLOAT_EQ(m.transparency, 0.25f);
  EXPECT_FLOAT_EQ(m.ior, 1.33f);
  EXPECT_TRUE(m.fresnel);
  EXPECT_THROW(parseScene(R"({"lights": [{"radius": -1}]})"), InputError);
  EXPECT_THROW(parseScene(R"({"objects": [{"shape": "sphere", "material": {"fresnel": 1}}]})"),
               InputError);
}
}  // namespace illum
