// The JSON scene format (docs/scene-format.md): model.md §8's keys plus transforms, meshes,
// generated primitives and the ray-tracer settings. Every key is optional and defaults to
// the struct defaults of scene.h & co. (which are model.md §4's values). Every error is an
// InputError `name:line:column: message` located at the offending value or key.

#include "illum/scene_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/json_value.h"
#include "core/scene_values.h"
#include "illum/error.h"
#include "illum/primitives.h"
#include "illum/texture.h"
#include "illum/transform.h"

namespace illum {
namespace {

using namespace detail;
using json::Location;
using json::Member;
using json::Value;

constexpr float kPi = 3.14159265358979323846f;
// Largest resolutions: ~17 M triangles for a sphere or torus at 4096, ~13 M for a cube at
// 1024 (6 faces of 1024 x 1024 quads), so that a typo cannot exhaust the memory.
constexpr int kMaxRoundResolution = 4096;
constexpr int kMaxGridResolution = 1024;
constexpr int kMaxDepth = 1000;  // raytrace.depth
// Triangles of a whole scene (about 150 bytes each once rendered: 3 GB at the limit).
constexpr std::size_t kMaxSceneTriangles = 20000000;
constexpr int kMaxSamples = 65536;  // raytrace.samples

const std::vector<const char*> kShapes = {"sphere", "cube",  "cylinder", "cone",
                                          "torus",  "plane", "mesh"};
const std::vector<const char*> kModels = {"course", "opengl", "phong", "blinn-phong"};

// Reads one parsed document into a Scene; `name` prefixes every message. The typed values
// (numbers, vectors, ranges) come from SceneValues (scene_values.h).
class SceneReader : private SceneValues {
 public:
  SceneReader(std::string name, std::string baseDir, const SceneAssets& assets)
      : SceneValues(std::move(name)), baseDir_(std::move(baseDir)), assets_(assets) {}

  Scene read(const Value& root) {
    expectObject(root, "scene");
    checkKeys(root,
              {"camera", "lights", "model", "background", "ambient", "objects", "overlays",
               "raytrace", "$schema", "comment"},
              "the scene");
    Scene scene;
    if (const Value* v = root.find("$schema")) string(*v, "$schema");
    if (const Value* v = root.find("camera")) scene.camera = camera(*v);
    if (const Value* v = root.find("lights")) scene.lights = lights(*v);
    if (const Value* v = root.find("model")) scene.model = model(*v);
    if (const Value* v = root.find("background")) scene.background = color(*v, "background");
    if (const Value* v = root.find("ambient")) scene.ambient = lightColor(*v, "ambient");
    if (const Value* v = root.find("raytrace")) scene.raytrace = raytrace(*v);
    if (const Value* v = root.find("objects")) {
      expectArray(*v, "objects");
      for (std::size_t i = 0; i < v->items().size(); ++i)
        scene.objects.push_back(object(v->items()[i], "objects[" + std::to_string(i) + "]"));
    }
    if (const Value* v = root.find("overlays")) {
      expectArray(*v, "overlays");
      for (std::size_t i = 0; i < v->items().size(); ++i)
        scene.overlays.push_back(overlay(v->items()[i], "overlays[" + std::to_string(i) + "]"));
    }
    scene.sourceFiles = files_;
    return scene;
  }

 private:
  std::string baseDir_;
  const SceneAssets& assets_;
  mutable std::vector<std::string> files_;  ///< textures and meshes read
  mutable std::size_t triangles_ = 0;       ///< of the objects read so far

  // --- camera ----------------------------------------------------------------------------

  Camera camera(const Value& v) const {
    expectObject(v, "camera");
    checkKeys(v, {"position", "target", "up", "fovy", "near", "far", "theta", "phi", "dist"},
              "\"camera\"");
    Camera cam;
    if (const Value* t = v.find("target")) cam.target = point(*t, "target");
    const Member* position = v.findMember("position");
    const Member* spherical = nullptr;
    for (const char* key : {"theta", "phi", "dist"})
      if (const Member* m = v.findMember(key);
          m && (!spherical || before(m->keyLocation, spherical->keyLocation)))
        spherical = m;
    if (position && spherical)
      fail(spherical->keyLocation, "camera " + quoted(spherical->key) +
                                       " cannot be combined with \"position\"; give either "
                                       "\"position\" or \"theta\"/\"phi\"/\"dist\"");
    if (spherical) {
      // model.md §4's defaults: θ = π/4, φ = asin(1/√3), dist = 5√3, i.e. (5,5,5) about the origin.
      float theta = kPi / 4.0f, phi = std::asin(1.0f / std::sqrt(3.0f)),
            dist = 5.0f * std::sqrt(3.0f);
      if (const Value* x = v.find("theta")) theta = number(*x, "theta");
      if (const Value* x = v.find("phi")) phi = number(*x, "phi");
      if (const Value* x = v.find("dist")) dist = length(*x, "dist");
      const glm::vec3 target = cam.target;
      cam = Camera::spherical(theta, phi, dist, target);
      for (int i = 0; i < 3; ++i)
        if (!(std::fabs(cam.position[i]) <= kMaxCoordinate))
          fail(spherical->keyLocation,
               "the camera at \"dist\" " + num(dist) +
                   " from \"target\" lies outside illum's range (coordinates within ±1e6)");
    } else if (position) {
      cam.position = point(position->value, "position");
    }
    if (const Value* x = v.find("fovy")) {
      cam.fovy = number(*x, "fovy");
      if (!(cam.fovy >= kMinFovy && cam.fovy <= kMaxFovy))
        fail(x->location(), "\"fovy\" must be in [0.001,179] degrees, got " + num(x->asNumber()));
    }
    if (const Value* x = v.find("near")) cam.near = length(*x, "near");
    if (const Value* x = v.find("far")) cam.far = numberIn(*x, "far", -kMaxFar, kMaxFar);
    if (!(cam.far > cam.near)) {
      const Value* at = v.find("far") ? v.find("far") : v.find("near");
      fail(at->location(),
           "\"far\" (" + num(cam.far) + ") must be greater than \"near\" (" + num(cam.near) + ")");
    }
    const Value* up = v.find("up");
    if (up) {
      // Normalised in double, so that a tiny (even denormal) up vector keeps its direction.
      const glm::dvec3 u(nonZeroVec3(*up, "up"));
      cam.up = glm::vec3(u / glm::length(u));
    }
    const glm::vec3 view = cam.target - cam.position;
    if (glm::length(view) < 1e-6f) {
      const Value* at = position ? &position->value : v.find("target");
      fail(at ? at->location() : v.location(), "camera \"position\" must differ from \"target\"");
    }
    // Looking straight along "up" is allowed: the camera then takes +Y as its up axis
    // (Camera::basis), so a top view needs no extra key.
    return cam;
  }

  static bool before(Location a, Location b) {
    return a.line < b.line || (a.line == b.line && a.column < b.column);
  }

  // --- lights ----------------------------------------------------------------------------

  std::vector<PointLight> lights(const Value& v) const {
    expectArray(v, "lights");
    std::vector<PointLight> out;
    for (std::size_t i = 0; i < v.items().size(); ++i) {
      const Value& l = expectObject(v.items()[i], "lights[" + std::to_string(i) + "]");
      checkKeys(l, {"position", "ambient", "diffuse", "specular", "intensity", "radius", "samples"},
                "a light");
      PointLight light;
      if (const Value* x = l.find("position")) light.position = point(*x, "position");
      if (const Value* x = l.find("ambient")) light.ambient = lightColor(*x, "ambient");
      if (const Value* x = l.find("diffuse")) light.diffuse = lightColor(*x, "diffuse");
      if (const Value* x = l.find("specular")) light.specular = lightColor(*x, "specular");
      if (const Value* x = l.find("intensity")) {
        const float k =
            numberIn(*x, "intensity", 0.0, kMaxLightValue, "illum's range of light values");
        light.ambient *= k;
        light.diffuse *= k;
        light.specular *= k;
        for (const glm::vec3& c : {light.ambient, light.diffuse, light.specular})
          for (int ch = 0; ch < 3; ++ch)
            if (!(c[ch] <= kMaxLightValue))
              fail(x->location(), "\"intensity\" " + num(k) +
                                      " makes a light colour channel exceed 1e6 (illum's range)");
      }
      if (const Value* x = l.find("radius"))
        light.radius = numberIn(*x, "radius", 0.0, kMaxLength, "illum's range of lengths");
      if (const Value* x = l.find("samples"))
        light.samples = integer(*x, "samples", 1, kMaxSamples);
      out.push_back(light);
    }
    return out;
  }

  // --- overlays --------------------------------------------------------------------------

  // {"type": "line", "from", "to"} | {"type": "arrow", "from", "to"} |
  // {"type": "point", "position"} | {"type": "axes", "origin", "length"}; all take "color".
  OverlayItem overlay(const Value& v, const std::string& field) const {
    expectObject(v, field);
    const Value* type = v.find("type");
    if (!type) fail(v.location(), field + " needs a \"type\": line, arrow, point or axes");
    const std::string& t = string(*type, "type");
    OverlayItem it;
    if (t == "line" || t == "arrow") {
      checkKeys(v, {"type", "from", "to", "color"}, "a " + t + " overlay");
      it.kind = t == "line" ? OverlayItem::Kind::Line : OverlayItem::Kind::Arrow;
      if (const Value* x = v.find("from")) it.from = point(*x, "from");
      const Value* to = v.find("to");
      if (!to) fail(v.location(), "a " + t + " overlay needs \"to\"");
      it.to = point(*to, "to");
    } else if (t == "point") {
      checkKeys(v, {"type", "position", "color"}, "a point overlay");
      it.kind = OverlayItem::Kind::Point;
      const Value* p = v.find("position");
      if (!p) fail(v.location(), "a point overlay needs \"position\"");
      it.from = point(*p, "position");
    } else if (t == "axes") {
      checkKeys(v, {"type", "origin", "length"}, "an axes overlay");
      it.kind = OverlayItem::Kind::Axes;
      if (const Value* x = v.find("origin")) it.from = point(*x, "origin");
      if (const Value* x = v.find("length")) it.length = length(*x, "length");
    } else {
      fail(type->location(),
           "unknown overlay type " + quoted(t) + "; expected one of: line, arrow, point, axes");
    }
    if (const Value* c = v.find("color")) it.color = color(*c, "color");
    return it;
  }

  // --- model, raytrace -------------------------------------------------------------------

  Model model(const Value& v) const {
    const std::string& s = string(v, "model");
    static const Model values[] = {Model::Course, Model::OpenGL, Model::Phong, Model::BlinnPhong};
    for (std::size_t i = 0; i < kModels.size(); ++i)
      if (s == kModels[i]) return values[i];
    fail(v.location(), "unknown model " + quoted(s) + "; expected one of: " + joinNames(kModels));
  }

  RaytraceSettings raytrace(const Value& v) const {
    expectObject(v, "raytrace");
    checkKeys(v, {"shadows", "depth", "samples", "seed"}, "\"raytrace\"");
    RaytraceSettings r;
    if (const Value* x = v.find("shadows")) r.shadows = boolean(*x, "shadows");
    if (const Value* x = v.find("depth")) r.depth = integer(*x, "depth", 0, kMaxDepth);
    if (const Value* x = v.find("samples")) r.samples = integer(*x, "samples", 1, kMaxSamples);
    if (const Value* x = v.find("seed"))
      r.seed = static_cast<unsigned>(integer(*x, "seed", 0, 2147483647));
    return r;
  }

  // --- materials -------------------------------------------------------------------------

  Material material(const Value& v) const {
    expectObject(v, "material");
    checkKeys(v,
              {"color", "ambi", "diff", "spec", "shine", "alpha", "reflection", "transparency",
               "ior", "fresnel", "texture", "bump", "normal_map"},
              "\"material\"");
    Material m;
    if (const Value* x = v.find("texture")) {
      m.texture = texture(*x, "texture");
      m.color = glm::vec3(1.0f);  // a textured material is the texture's colour unless tinted
    }
    if (const Value* x = v.find("color")) m.color = color(*x, "color");
    if (const Value* x = v.find("bump")) {
      expectObject(*x, "bump");
      checkKeys(*x, {"image", "waves", "scale"}, "\"bump\"");
      const Value* image = x->find("image");
      const Value* waves = x->find("waves");
      if ((image != nullptr) == (waves != nullptr))
        fail(x->location(),
             "\"bump\" needs exactly one of \"image\" (a height map) or \"waves\" (a frequency)");
      if (image)
        m.bump = imageTexture(*image, "image");
      else {
        m.bump.kind = Texture::Kind::Waves;
        m.bump.scale = length(*waves, "waves");
      }
      if (const Value* k = x->find("scale"))
        m.bumpScale = numberIn(*k, "scale", -kMaxLength, kMaxLength);
    }
    if (const Value* x = v.find("normal_map")) m.normalMap = imageTexture(*x, "normal_map");
    if (const Value* x = v.find("ambi")) m.ambi = numberIn(*x, "ambi", 0.0f, 1.0f);
    if (const Value* x = v.find("diff")) m.diff = numberIn(*x, "diff", 0.0f, 1.0f);
    if (const Value* x = v.find("spec")) m.spec = numberIn(*x, "spec", 0.0f, 1.0f);
    if (const Value* x = v.find("shine")) m.shine = numberIn(*x, "shine", 0.0f, 1.0f);
    if (const Value* x = v.find("alpha")) m.alpha = numberIn(*x, "alpha", 0.0f, 1.0f);
    if (const Value* x = v.find("reflection"))
      m.reflection = numberIn(*x, "reflection", 0.0f, 1.0f);
    if (const Value* x = v.find("transparency"))
      m.transparency = numberIn(*x, "transparency", 0.0f, 1.0f);
    if (const Value* x = v.find("ior")) m.ior = numberIn(*x, "ior", kMinIor, kMaxIor);
    if (const Value* x = v.find("fresnel")) m.fresnel = boolean(*x, "fresnel");
    return m;
  }

  // --- transforms ------------------------------------------------------------------------

  // A transform: one object {translate, rotate, scale | matrix} = T * R * S, or an array of
  // single-step objects applied in order (M = step_n * ... * step_1).
  glm::mat4 transform(const Value& v) const {
    if (v.isObject()) return transformObject(v, false);
    if (!v.isArray()) wrongType(v, "transform", "an object or an array of objects");
    glm::mat4 m(1.0f);
    for (std::size_t i = 0; i < v.items().size(); ++i) {
      const Value& step = expectObject(v.items()[i], "transform[" + std::to_string(i) + "]");
      m = transformObject(step, true) * m;
    }
    return m;
  }

  glm::mat4 transformObject(const Value& v, bool singleStep) const {
    checkKeys(v, {"translate", "rotate", "scale", "matrix"}, "\"transform\"");
    int steps = 0;
    for (const Member& mb : v.members()) steps += mb.key != "comment";
    if (singleStep && steps != 1)
      fail(v.location(),
           "each step of a \"transform\" array must have exactly one of: translate, "
           "rotate, scale, matrix; got " +
               std::to_string(steps));
    if (const Member* mx = v.findMember("matrix")) {
      if (steps > 1)
        fail(mx->keyLocation,
             "\"matrix\" cannot be combined with \"translate\", \"rotate\" or "
             "\"scale\" in one transform object");
      return matrix(mx->value);
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (const Value* x = v.find("translate")) t = translation(point(*x, "translate"));
    if (const Value* x = v.find("rotate")) r = rotate(*x);
    if (const Value* x = v.find("scale")) s = scale(*x);
    return t * r * s;
  }

  glm::mat4 rotate(const Value& v) const {
    float angle = 0.0f;
    glm::vec3 axis(0.0f, 0.0f, 1.0f);
    if (v.isArray()) {
      if (v.items().size() != 4)
        fail(v.location(),
             "\"rotate\" must be an object {\"angle\", \"axis\"} or an array "
             "[angle, ax, ay, az] of 4 numbers, got an array of " +
                 std::to_string(v.items().size()));
      const std::vector<float> a = numbers(v, "rotate", 4);
      angle = a[0];
      axis = glm::vec3(a[1], a[2], a[3]);
      if (axis == glm::vec3(0.0f))
        fail(v.location(), "\"rotate\" axis must not be the zero vector");
    } else if (v.isObject()) {
      checkKeys(v, {"angle", "axis"}, "\"rotate\"");
      const Value* a = v.find("angle");
      if (!a) fail(v.location(), "\"rotate\" needs an \"angle\" (degrees)");
      angle = number(*a, "angle");
      if (const Value* x = v.find("axis")) axis = nonZeroVec3(*x, "axis");
    } else {
      wrongType(v, "rotate", "an object {\"angle\", \"axis\"} or an array [angle, ax, ay, az]");
    }
    return rotation(angle, glm::normalize(axis));
  }

  glm::mat4 scale(const Value& v) const {
    glm::vec3 s;
    if (v.isNumber()) {
      s = glm::vec3(number(v, "scale"));
    } else if (v.isArray()) {
      s = vec3(v, "scale");
    } else {
      wrongType(v, "scale", "a number or an array of 3 numbers");
    }
    if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f)
      fail(v.location(), "\"scale\" must not be zero (in any component)");
    for (int i = 0; i < 3; ++i)
      if (!(std::fabs(s[i]) >= static_cast<float>(kMinLength) &&
            std::fabs(s[i]) <= static_cast<float>(kMaxLength)))
        fail(v.location(),
             "\"scale\" factors must be within [1e-06, 1e+06] in magnitude "
             "(illum's range of lengths), got " +
                 num(s[i]));
    return scaling(s);
  }

  // 16 numbers, row-major as written; the last row must be 0 0 0 1.
  glm::mat4 matrix(const Value& v) const {
    const std::vector<float> a = numbers(v, "matrix", 16);
    if (a[12] != 0.0f || a[13] != 0.0f || a[14] != 0.0f || a[15] != 1.0f)
      fail(v.location(), "\"matrix\" must be affine: its last row must be 0, 0, 0, 1");
    glm::mat4 m(1.0f);
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col) m[col][row] = a[static_cast<std::size_t>(row * 4 + col)];
    const float det = glm::determinant(glm::mat3(m));
    if (!(std::fabs(det) > 1e-12f) || !std::isfinite(det))
      fail(v.location(), "\"matrix\" must be invertible (its 3x3 part has determinant 0)");
    return m;
  }

  // --- objects ---------------------------------------------------------------------------

  Object object(const Value& v, const std::string& field) const {
    expectObject(v, field);
    const Value* shapeValue = v.find("shape");
    if (!shapeValue)
      fail(v.location(), "object has no \"shape\"; expected one of: " + joinNames(kShapes));
    const std::string& shape = string(*shapeValue, "shape");
    bool known = false;
    for (const char* s : kShapes) known = known || shape == s;
    if (!known)
      fail(shapeValue->location(),
           "unknown shape " + quoted(shape) + "; expected one of: " + joinNames(kShapes));

    std::vector<const char*> keys = {"shape", "name", "material", "transform"};
    const auto add = [&keys](std::initializer_list<const char*> more) {
      keys.insert(keys.end(), more.begin(), more.end());
    };
    if (shape == "sphere")
      add({"center", "radius", "resolution"});
    else if (shape == "cube" || shape == "plane")
      add({"center", "size", "resolution"});
    else if (shape == "cylinder" || shape == "cone")
      add({"center", "radius", "height", "resolution"});
    else if (shape == "torus")
      add({"center", "major", "minor", "resolution"});
    else if (shape == "mesh")
      add({"file"});
    checkKeys(v, keys, "a " + shape + " object");

    Object obj;
    obj.name = shape;  // as Object::sphere and Object::meshObject name theirs
    if (const Value* x = v.find("name")) obj.name = string(*x, "name");
    if (const Value* x = v.find("material")) obj.material = material(*x);
    glm::mat4 placement(1.0f);
    if (const Value* x = v.find("transform")) placement = transform(*x);

    glm::vec3 center(0.0f);
    if (const Value* x = v.find("center")) center = point(*x, "center");
    const auto get = [&](const char* key, float fallback) {
      const Value* x = v.find(key);
      return x ? length(*x, key) : fallback;
    };
    const bool round = shape != "cube" && shape != "plane";
    const int defaultResolution = round ? 32 : 1;
    const Value* resolutionValue = v.find("resolution");
    const int resolution = resolutionValue
                               ? integer(*resolutionValue, "resolution", round ? 3 : 1,
                                         round ? kMaxRoundResolution : kMaxGridResolution)
                               : defaultResolution;
    obj.kind = Object::Kind::Mesh;
    obj.worldFromObject = placement * translation(center);
    checkPlacement(v, obj.worldFromObject);
    reserveTriangles(v, resolutionValue, estimatedTriangles(shape, resolution, resolutionValue));

    if (shape == "sphere") {
      const float radius = get("radius", 1.0f);
      if (resolutionValue) {
        obj.mesh = makeSphere(radius, resolution);
      } else {
        // Exact sphere: the unit sphere mapped by worldFromObject (model.md §8).
        obj.kind = Object::Kind::Sphere;
        obj.worldFromObject = obj.worldFromObject * scaling(glm::vec3(radius));
      }
    } else if (shape == "cube") {
      obj.mesh = makeCube(get("size", 1.0f), resolution);
    } else if (shape == "plane") {
      obj.mesh = makePlane(get("size", 10.0f), resolution);
    } else if (shape == "cylinder") {
      const float radius = get("radius", 1.0f);
      obj.mesh = makeCylinder(radius, get("height", 2.0f), resolution);
    } else if (shape == "cone") {
      const float radius = get("radius", 1.0f);
      obj.mesh = makeCone(radius, get("height", 2.0f), resolution);
    } else if (shape == "torus") {
      const float major = get("major", 1.0f);
      const float minor = get("minor", 0.25f);
      if (!(minor < major)) {
        const Value* at = v.find("minor") ? v.find("minor") : v.find("major");
        fail(at->location(),
             "\"minor\" (" + num(minor) + ") must be smaller than \"major\" (" + num(major) + ")");
      }
      obj.mesh = makeTorus(major, minor, resolution);
    } else {  // mesh
      obj.worldFromObject = placement;
      const Value* file = v.find("file");
      if (!file) fail(v.location(), "a mesh object needs a \"file\"");
      obj.mesh = meshFile(*file);
      reserveTriangles(v, nullptr, obj.mesh.triangles.size());
    }
    checkWorldBounds(v, obj);
    return obj;
  }

  // Upper bounds of the triangles a primitive is tessellated into (primitives.cpp).
  static std::size_t estimatedTriangles(const std::string& shape, int res, const Value* given) {
    const std::size_t r = static_cast<std::size_t>(res);
    if (shape == "sphere") return given ? 2 * r * (r / 2 + 1) : 0;
    if (shape == "torus") return 2 * r * (r / 2 + 1);
    if (shape == "cube") return 12 * r * r;
    if (shape == "plane") return 2 * r * r;
    if (shape == "cylinder" || shape == "cone") return 8 * r;
    return 0;  // mesh files are counted once read
  }

  // Keeps the scene within kMaxSceneTriangles, so that a typo cannot exhaust the memory.
  void reserveTriangles(const Value& v, const Value* at, std::size_t n) const {
    triangles_ += n;
    if (triangles_ > kMaxSceneTriangles)
      fail(at ? at->location() : v.location(),
           "the scene would have " + std::to_string(triangles_) +
               " triangles, more than illum's limit of 20000000 (lower the \"resolution\")");
  }

  // An object's placement must keep its axes within illum's lengths and not flatten it (the
  // normal matrix, its inverse transpose, must stay finite in single precision).
  void checkPlacement(const Value& object, const glm::mat4& m) const {
    const Value* t = object.find("transform");
    const Value& v = t ? *t : object;
    const glm::dmat3 a{glm::mat3(m)};
    double product = 1.0;
    for (int c = 0; c < 3; ++c) {
      const double n = glm::length(a[c]);
      if (!(n >= kMinLength * (1 - kSlack) && n <= kMaxLength * (1 + kSlack)))
        fail(v.location(), "the object's placement scales an axis by " + approx(n) +
                               "; illum's range of lengths is [1e-06, 1e+06]");
      product *= n;
    }
    const double flatness = std::fabs(glm::determinant(a)) / product;
    if (!(flatness >= 1e-6))
      fail(v.location(), "the object's \"transform\" flattens it (its 3x3 part is singular)");
  }

  // Every point of the object in world space within ±kMaxCoordinate, and the object not
  // smaller than kMinLength (Embree cannot build a tree over vanishing boxes).
  void checkWorldBounds(const Value& v, const Object& obj) const {
    glm::dvec3 lo(-1.0), hi(1.0);  // the unit sphere of an exact sphere
    if (obj.kind == Object::Kind::Mesh) {
      if (obj.mesh.positions.empty()) return;
      glm::vec3 l, h;
      obj.mesh.bounds(l, h);
      lo = glm::dvec3(l);
      hi = glm::dvec3(h);
    }
    const glm::dmat4 m(obj.worldFromObject);
    glm::dvec3 wlo(std::numeric_limits<double>::infinity()), whi(-wlo);
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y,
                         (corner & 4) ? hi.z : lo.z);
      const glm::dvec3 w(m * glm::dvec4(p, 1.0));
      wlo = glm::min(wlo, w);
      whi = glm::max(whi, w);
    }
    for (int i = 0; i < 3; ++i)
      if (!(std::fabs(wlo[i]) <= kMaxCoordinate * (1 + kSlack) &&
            std::fabs(whi[i]) <= kMaxCoordinate * (1 + kSlack)))
        fail(v.location(), "the object reaches " +
                               approx(std::fabs(wlo[i]) > std::fabs(whi[i]) ? wlo[i] : whi[i]) +
                               " in world space; illum's range is coordinates within ±1e6");
    const double extent = std::max({whi.x - wlo.x, whi.y - wlo.y, whi.z - wlo.z});
    if (!(extent >= kMinLength * (1 - kSlack)))
      fail(v.location(), "the object is " + approx(extent) +
                             " across in world space; illum's smallest length is 1e-06");
  }

  // --- textures --------------------------------------------------------------------------

  std::string resolve(const std::string& file) const {
    const std::filesystem::path given(file);
    return given.is_absolute() ? file : (std::filesystem::path(baseDir_) / given).string();
  }

  // An image file (a string), located at the value on failure.
  Texture imageTexture(const Value& v, const std::string& field) const {
    const std::string& file = string(v, field);
    if (file.empty()) fail(v.location(), quoted(field) + " must not be empty");
    if (!assets_.image)
      fail(v.location(),
           "cannot load texture " + quoted(file) + ": this program reads no image files");
    try {
      files_.push_back(resolve(file));
      return assets_.image(resolve(file));
    } catch (const InputError& e) {
      std::string reason = e.what();
      const std::string prefix = resolve(file) + ": ";
      if (reason.compare(0, prefix.size(), prefix) == 0) reason.erase(0, prefix.size());
      fail(v.location(), "cannot load texture " + quoted(file) + ": " + reason);
    }
  }

  // "file.png" | {"image": "file.png"} | {"checker": {"scale": 8, "colors": [[1,1,1],[0,0,0]]}}
  Texture texture(const Value& v, const std::string& field) const {
    if (v.isString()) return imageTexture(v, field);
    expectObject(v, field);
    checkKeys(v, {"image", "checker"}, quoted(field));
    if (const Value* x = v.find("image")) return imageTexture(*x, "image");
    const Value* c = v.find("checker");
    if (!c) fail(v.location(), quoted(field) + " needs \"image\" or \"checker\"");
    expectObject(*c, "checker");
    checkKeys(*c, {"scale", "colors"}, "\"checker\"");
    Texture t;
    t.kind = Texture::Kind::Checker;
    if (const Value* x = c->find("scale")) t.scale = length(*x, "scale");
    if (const Value* x = c->find("colors")) {
      expectArray(*x, "colors");
      if (x->items().size() != 2) fail(x->location(), "\"colors\" must be an array of 2 colours");
      t.colorA = color(x->items()[0], "colors[0]");
      t.colorB = color(x->items()[1], "colors[1]");
    }
    return t;
  }

  Mesh meshFile(const Value& v) const {
    const std::string& file = string(v, "file");
    if (file.empty()) fail(v.location(), "\"file\" must not be empty");
    if (!assets_.mesh)
      fail(v.location(), "cannot load mesh " + quoted(file) + ": this program reads no mesh files");
    const std::string resolved = resolve(file);
    try {
      files_.push_back(resolved);
      return assets_.mesh(resolved);
    } catch (const InputError& e) {
      // loadMesh says `resolved: reason`; keep the reason only.
      std::string reason = e.what();
      const std::string prefix = resolved + ": ";
      if (reason.compare(0, prefix.size(), prefix) == 0) reason.erase(0, prefix.size());
      fail(v.location(), "cannot load mesh " + quoted(file) + ": " + reason);
    }
  }
};

}  // namespace

Scene parseScene(const std::string& text, const std::string& name, const std::string& baseDir,
                 const SceneAssets& assets) {
  const Value root = json::parse(text, name);
  return SceneReader(name, baseDir.empty() ? "." : baseDir, assets).read(root);
}

}  // namespace illum
