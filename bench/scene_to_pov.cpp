// scene_to_pov: writes a POV-Ray 3.7 scene equivalent to an illum scene file, so that the
// two renderers can be timed and compared on the same picture (bench/compare_povray.sh).
//
//   scene_to_pov SCENE.json OUT.pov [--width W --height H]
//
// The image size only enters the camera (POV-Ray's horizontal `angle` and the `right`
// vector's length follow the aspect ratio); render with the same +W/+H.
//
// The mapping (model.md §2, §7):
//   course model   phong = spec·shine, phong_size = 1/(1−shine)  (POV's phong is
//                  phong·(R·V)^phong_size·light colour, untinted, zero where N·L ≤ 0: the
//                  course's highlight). shine ≥ 1 (a highlight of zero width) writes phong 0.
//   phong model    phong = spec, phong_size = 128·shine
//   blinn-phong    specular = spec, roughness = 1/(128·shine)   (POV's specular is Blinn's)
//   opengl model   not representable (infinite viewer, per-light ambient): refused.
//   ambient        ambi × Col × scene ambient: finish `ambient ambi` and
//                  global_settings `ambient_light`.
//   diffuse        `diffuse diff`, `brilliance 1`; no `diffuse albedo`, no emission, no
//                  radiosity; objects are `no_shadow` unless the scene asks for shadows
//                  (not `shadowless` lights: POV-Ray's shadowless lights give no highlights).
//   lights         POV-Ray has one colour per light; the light's *diffuse* colour is used
//                  and a warning is printed where its specular colour differs.
//   gamma          `assumed_gamma 1.0`; render with File_Gamma=1.0 so the PNG holds the
//                  linear, clamped values that illum writes.
//   camera         right-handed: `right -x·aspect` flips POV's default left-handed frame;
//                  `sky` is the scene's up; fovy (vertical) becomes POV's horizontal angle.
//                  POV-Ray has no near/far planes: objects outside [near, far] would show.
//
// Ray-traced effects (model.md §8, Whitted: local + kr × mirror colour + kt × refracted colour):
//   shadows        raytrace.shadows: objects cast shadows (no `no_shadow`); otherwise every
//                  object is `no_shadow`. Lights are never `shadowless` (see above). Area
//                  lights (radius > 0) are not converted: POV-Ray's area_light samples a
//                  grid, not illum's disc (warning; the light stays a point).
//   mirrors        kr > 0: `reflection { rgb kr fresnel off falloff 1 exponent 1 metallic 0 }`,
//                  plain constant mirror reflection added to the local colour (no
//                  `conserve_energy`, so the local terms are not scaled down). Fresnel
//                  materials (`fresnel` with kt > 0) are refused: illum's Schlick split of
//                  kt has no POV-Ray match (fresnel without kt changes nothing in illum).
//   depth          illum's depth d means the primary hit plus up to d bounces; POV-Ray counts
//                  the primary ray as trace level 1, so `max_trace_level d + 1` (POV-Ray's
//                  limit is 256). Past it both add nothing: illum skips the mirror term,
//                  POV-Ray returns black for the ray. `adc_bailout 0`: POV-Ray must not drop
//                  weak reflections (its default drops rays of weight < 1/255, e.g. kr 0.3
//                  after 5 bounces).
//   transparency   kt > 0: pigment `transmit kt` and `interior { ior }`. POV-Ray multiplies
//                  the ambient and diffuse terms of a transmitting surface by (1 − kt) (not
//                  its highlights) where Whitted adds them whole, so ambient and diffuse are
//                  divided by (1 − kt) (kt = 1 is refused). POV-Ray's transparent objects
//                  cast filtered shadows, illum's full ones: with shadows the object is
//                  written twice, the transparent one `no_shadow` and an opaque twin
//                  `no_image no_reflection` that only casts the shadow. POV-Ray treats the
//                  object as a solid, illum decides entering/leaving from each hit's geometric
//                  normal: the same for closed objects. Checked on a glass sphere (kt 0.6,
//                  ior 1 and 1.5, with and without shadows): 100 % of pixels within 2/255.
//                  Fresnel (`fresnel`) materials are refused. (A warning is still printed:
//                  open meshes and intersecting transparent objects are not checked.)

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vector_relational.hpp>
#include <memory>
#include <stdexcept>
#include <string>

#include "illum/error.h"
#include "illum/io/scene_files.h"
#include "illum/mesh.h"
#include "illum/scene.h"
#include "illum/scene_file.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

void vec(std::FILE* f, glm::vec3 v) {
  std::fprintf(f, "<%.8g, %.8g, %.8g>", static_cast<double>(v.x), static_cast<double>(v.y),
               static_cast<double>(v.z));
}

// True if M is a uniform scale followed by a translation (a plain POV-Ray sphere).
bool uniformScaleTranslate(const glm::mat4& M, glm::vec3& center, float& radius) {
  const float s = M[0][0];
  const float eps = 1e-6f * std::fabs(s);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      const float want = c == r ? s : 0.0f;
      if (std::fabs(M[c][r] - want) > eps) return false;
    }
  if (M[0][3] != 0.0f || M[1][3] != 0.0f || M[2][3] != 0.0f || M[3][3] != 1.0f) return false;
  center = glm::vec3(M[3]);
  radius = std::fabs(s);
  return radius > 0.0f;
}

void finish(std::FILE* f, const illum::Material& m, illum::Model model, bool shadows) {
  const double col[3] = {m.color.r, m.color.g, m.color.b};
  const double kt = m.transparency;
  // POV-Ray scales a transmitting surface's local terms by (1 − kt); Whitted does not.
  const double undo = kt > 0.0 ? 1.0 / (1.0 - kt) : 1.0;
  if (kt > 0.0)
    std::fprintf(f, "  texture {\n    pigment { color rgbt <%.9g, %.9g, %.9g, %.9g> }\n", col[0],
                 col[1], col[2], kt);
  else
    std::fprintf(f, "  texture {\n    pigment { color rgb <%.9g, %.9g, %.9g> }\n", col[0], col[1],
                 col[2]);
  std::fprintf(f,
               "    finish {\n      ambient %.9g\n      emission 0\n      diffuse %.9g\n"
               "      brilliance 1\n",
               undo * m.ambi, undo * m.diff);
  const double spec = m.spec, shine = m.shine;  // POV-Ray does not scale highlights by 1 − kt
  switch (model) {
    case illum::Model::Course:
      if (shine >= 1.0) {
        // illum's limit for shine = 1 is a highlight of zero width (nothing visible).
        std::fprintf(f, "      phong 0\n");
      } else {
        std::fprintf(f, "      phong %.9g\n      phong_size %.9g\n", spec * shine,
                     1.0 / (1.0 - shine));
      }
      std::fprintf(f, "      specular 0\n");
      break;
    case illum::Model::Phong:
      std::fprintf(f, "      phong %.9g\n      phong_size %.9g\n      specular 0\n", spec,
                   128.0 * shine);
      break;
    case illum::Model::BlinnPhong:
      std::fprintf(f, "      phong 0\n      specular %.9g\n      roughness %.9g\n", spec,
                   shine > 0.0 ? 1.0 / (128.0 * shine) : 1.0);
      break;
    case illum::Model::OpenGL:
      break;  // refused earlier
  }
  if (m.reflection > 0.0f) {
    // Constant mirror reflection: kr × the colour seen along the mirror direction, added to
    // the local colour, untinted, whatever the angle.
    const double kr = m.reflection;
    std::fprintf(f,
                 "      reflection { rgb <%.9g, %.9g, %.9g> fresnel off falloff 1 exponent 1 "
                 "metallic 0 }  // no conserve_energy\n",
                 kr, kr, kr);
  } else {
    std::fprintf(f, "      reflection 0\n");
  }
  std::fprintf(f, "    }\n  }\n");
  if (kt > 0.0) std::fprintf(f, "  interior { ior %.9g }\n", static_cast<double>(m.ior));
  // A transparent object's shadow is cast by its opaque twin (shadowTwin) instead.
  if (!shadows || kt > 0.0) std::fprintf(f, "  no_shadow\n");
}

// The body of an object that only casts shadows: invisible to camera and refracted rays
// (no_image) and to mirrors (no_reflection). illum's transparent objects cast full shadows.
void shadowTwin(std::FILE* f) {
  std::fprintf(f,
               "  texture { pigment { color rgb 0 } finish { ambient 0 diffuse 0 } }\n"
               "  no_image\n  no_reflection\n");
}

void writeMesh(std::FILE* f, const illum::Object& obj, illum::Model model, bool shadows,
               bool twin = false) {
  illum::Mesh world = illum::transformed(obj.mesh, obj.worldFromObject);
  world.computeNormalsIfMissing();
  std::fprintf(f, "// %s: %zu triangles, smooth (per-vertex normals), in world space\n",
               obj.name.c_str(), world.triangles.size());
  std::fprintf(f, "mesh2 {\n  vertex_vectors {\n    %zu", world.positions.size());
  for (const glm::vec3& p : world.positions) {
    std::fputs(",\n    ", f);
    vec(f, p);
  }
  std::fprintf(f, "\n  }\n  normal_vectors {\n    %zu", world.normals.size());
  for (const glm::vec3& n : world.normals) {
    std::fputs(",\n    ", f);
    vec(f, n);
  }
  std::fprintf(f, "\n  }\n  face_indices {\n    %zu", world.triangles.size());
  for (const glm::uvec3& t : world.triangles) std::fprintf(f, ",\n    <%u, %u, %u>", t.x, t.y, t.z);
  std::fprintf(f, "\n  }\n");
  if (twin)
    shadowTwin(f);
  else
    finish(f, obj.material, model, shadows);
  std::fprintf(f, "}\n");
}

void writeSphere(std::FILE* f, const illum::Object& obj, illum::Model model, bool shadows,
                 bool twin = false) {
  glm::vec3 c;
  float r = 0.0f;
  std::fprintf(f, "// %s: exact sphere\n", obj.name.c_str());
  if (uniformScaleTranslate(obj.worldFromObject, c, r)) {
    std::fputs("sphere {\n  ", f);
    vec(f, c);
    std::fprintf(f, ", %.9g\n", static_cast<double>(r));
  } else {
    // The unit sphere mapped by worldFromObject. POV-Ray's matrix acts on row vectors:
    // rows 1-3 are the images of x, y, z (glm's columns 0-2), row 4 the translation.
    const glm::mat4& M = obj.worldFromObject;
    std::fputs("sphere {\n  <0, 0, 0>, 1\n  matrix <", f);
    for (int c4 = 0; c4 < 4; ++c4)
      for (int r3 = 0; r3 < 3; ++r3)
        std::fprintf(f, "%.9g%s", static_cast<double>(M[c4][r3]),
                     c4 == 3 && r3 == 2 ? ">\n" : ", ");
  }
  if (twin)
    shadowTwin(f);
  else
    finish(f, obj.material, model, shadows);
  std::fprintf(f, "}\n");
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s SCENE.json OUT.pov [--width W] [--height H]\n", argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string in, out;
  int width = 1920, height = 1080;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--width" || a == "--height") && i + 1 < argc) {
      const int v = std::atoi(argv[++i]);
      if (v <= 0) return usage(argv[0]);
      (a == "--width" ? width : height) = v;
    } else if (a == "-h" || a == "--help") {
      usage(argv[0]);
      return 0;
    } else if (in.empty()) {
      in = a;
    } else if (out.empty()) {
      out = a;
    } else {
      return usage(argv[0]);
    }
  }
  if (in.empty() || out.empty()) return usage(argv[0]);

  try {
    const illum::Scene scene = illum::loadScene(in);
    if (scene.model == illum::Model::OpenGL)
      throw illum::InputError(in +
                              ": the \"opengl\" model (infinite viewer, per-light ambient) "
                              "has no POV-Ray equivalent");
    for (const illum::Object& o : scene.objects) {
      const illum::Material& m = o.material;
      if (m.fresnel && m.transparency > 0.0f)
        throw illum::InputError(in + ": " + o.name +
                                ": Fresnel-weighted transparency (\"fresnel\") has no POV-Ray "
                                "equivalent");
      if (m.transparency >= 1.0f)
        throw illum::InputError(in + ": " + o.name +
                                ": transparency 1 (no local colour in POV-Ray) cannot be matched");
      if (m.transparency > 0.0f)
        std::fprintf(stderr,
                     "scene_to_pov: warning: %s: transparency converted as a solid (POV-Ray's "
                     "interior); exact for closed, non-intersecting objects\n",
                     o.name.c_str());
    }
    for (const illum::PointLight& l : scene.lights)
      if (l.radius > 0.0f && scene.raytrace.shadows)
        std::fprintf(stderr,
                     "scene_to_pov: warning: area light (radius %g) converted as a point light: "
                     "hard shadows in POV-Ray\n",
                     static_cast<double>(l.radius));
    // illum: primary hit + up to depth bounces; POV-Ray: the primary ray is level 1.
    const int maxDepth = 255;
    if (scene.raytrace.depth > maxDepth)
      std::fprintf(stderr, "scene_to_pov: warning: depth %d clamped to %d (POV-Ray's limit)\n",
                   scene.raytrace.depth, maxDepth);
    const int traceLevel = std::min(scene.raytrace.depth, maxDepth) + 1;

    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(out.c_str(), "w"));
    if (!file) throw illum::InputError(out + ": cannot write: " + std::strerror(errno));
    std::FILE* f = file.get();
    static char buffer[1 << 20];
    std::setvbuf(f, buffer, _IOFBF, sizeof buffer);

    std::fprintf(f, "// POV-Ray 3.7 scene written by scene_to_pov from %s\n", in.c_str());
    std::fprintf(f, "// Render with File_Gamma=1.0 (+FN, -A) at +W%d +H%d.\n#version 3.7;\n\n",
                 width, height);
    std::fprintf(f, "global_settings {\n  assumed_gamma 1.0\n  ambient_light rgb ");
    vec(f, scene.ambient);
    std::fprintf(f,
                 "\n  max_trace_level %d  // illum depth %d: primary ray + %d bounces\n"
                 "  adc_bailout 0  // never drop weak reflections\n}\n\n",
                 traceLevel, scene.raytrace.depth, scene.raytrace.depth);
    std::fprintf(f, "background { color rgb ");
    vec(f, scene.background);
    std::fprintf(f, " }\n\n");

    // Camera: POV-Ray's horizontal angle from the vertical fovy and the aspect ratio.
    const illum::Camera& cam = scene.camera;
    const double aspect = static_cast<double>(width) / height;
    const double hfov =
        2.0 * std::atan(aspect * std::tan(0.5 * static_cast<double>(cam.fovy) * kPi / 180.0)) *
        180.0 / kPi;
    std::fprintf(f, "camera {\n  perspective\n  location ");
    vec(f, cam.position);
    std::fprintf(f, "\n  up <0, 1, 0>\n  right <%.9g, 0, 0>  // negative: right-handed\n", -aspect);
    std::fprintf(f, "  sky ");
    vec(f, cam.up);
    std::fprintf(f, "\n  angle %.9g  // horizontal; vertical fovy %.9g\n  look_at ", hfov,
                 static_cast<double>(cam.fovy));
    vec(f, cam.target);
    std::fprintf(f, "\n}\n\n");

    for (const illum::PointLight& l : scene.lights) {
      if (glm::any(glm::notEqual(l.diffuse, l.specular)))
        std::fprintf(stderr,
                     "scene_to_pov: warning: POV-Ray lights have one colour; using the diffuse "
                     "colour, the highlight's (specular) colour differs\n");
      std::fprintf(f, "light_source {\n  ");
      vec(f, l.position);
      std::fprintf(f, "\n  color rgb ");
      vec(f, l.diffuse);
      // Not `shadowless`: POV-Ray's shadowless lights are fill lights and give no
      // highlights. Without shadows the objects are `no_shadow` instead.
      std::fprintf(f, "\n}\n\n");
    }

    std::size_t spheres = 0, triangles = 0;
    for (const illum::Object& o : scene.objects) {
      if (o.kind == illum::Object::Kind::Sphere)
        ++spheres;
      else
        triangles += o.mesh.triangleCount();
      // A transparent object casting shadows is written twice: the visible, transparent
      // one (no_shadow) and its opaque, invisible twin that casts illum's full shadow.
      const int copies = scene.raytrace.shadows && o.material.transparency > 0.0f ? 2 : 1;
      for (int c = 0; c < copies; ++c) {
        if (o.kind == illum::Object::Kind::Sphere)
          writeSphere(f, o, scene.model, scene.raytrace.shadows, c == 1);
        else if (!o.mesh.triangles.empty())
          writeMesh(f, o, scene.model, scene.raytrace.shadows, c == 1);
      }
      std::fputc('\n', f);
    }
    if (std::fflush(f) != 0 || std::ferror(f)) throw illum::InputError(out + ": write failed");
    std::printf("%s -> %s: %zu objects, %zu spheres, %zu triangles\n", in.c_str(), out.c_str(),
                scene.objects.size(), spheres, triangles);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scene_to_pov: %s\n", e.what());
    return 1;
  }
  return 0;
}
