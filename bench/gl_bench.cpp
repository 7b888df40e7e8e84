// gl_bench: median frame times of the OpenGL renderer (illum::gl::Renderer) at 1280x720 on
// three scenes (the shine figure, a ~100k- and a ~1M-triangle torus), against
//   - a minimal OpenGL 3.3 program drawing the same buffers with the same compiled shaders
//     (what illum's own code costs per frame), and
//   - immediate mode as libg3x programs draw: a compatibility context, fixed-function
//     lighting (GL_LIGHT0 at (5,5,5), g3x_Material's glMaterial values), every triangle sent
//     from double arrays with glNormal3dv/glVertex3dv between one glBegin(GL_TRIANGLES) and
//     glEnd every frame (as the course's sphere.c draws), with and without back-face culling.
// illum is measured as it draws by default (on a software rasteriser it culls large meshes on
// the CPU first, DrawOptions::cpuCulling) and without CPU culling, which draws exactly what the
// minimal program draws (the overhead column compares those two).
// Each frame ends with glFinish(). Prints a Markdown table (docs/performance.md).
//
//   gl_bench [--width W] [--height H] [--budget SECONDS] [--max-frames N] [--min-frames N]
//            [--scenes shine,mesh100k,mesh1m] [--give-back-frame-memory]
// --give-back-frame-memory leaves glibc's trim threshold as it is (illum::gl::keepFrameMemory
// not called), to measure what keeping the frame memory gains.

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "gl/embedded_glsl.h"
#include "illum/cpu/figures.h"
#include "illum/gl/context.h"
#include "illum/gl/renderer.h"
#include "illum/gl/shader.h"
#include "illum/material.h"
#include "illum/primitives.h"
#include "illum/transform.h"

namespace {

using namespace illum;
using Clock = std::chrono::steady_clock;

struct Options {
  int width = 1280, height = 720;
  double budget = 10.0;  // seconds of measured frames per scene and 3 variants (after warm-up)
  int maxFrames = 30, minFrames = 5, warmup = 3;
  bool keepFrameMemory = true;  // --give-back-frame-memory: glibc's default, for comparison
  std::vector<std::string> scenes{"shine", "mesh100k", "mesh1m"};
};

struct BenchScene {
  std::string name;
  Scene scene;
  std::size_t triangles = 0;        // of the meshes (0 for the exact spheres: impostors)
  std::size_t sphereTriangles = 0;  // of the tessellated sphere standing in for each one
};

BenchScene makeBenchScene(const std::string& name) {
  BenchScene b;
  b.name = name;
  if (name == "shine") {
    b.scene = shineFigureScene();
    b.sphereTriangles = makeSphere(1.0f, 32).triangleCount();
    return b;
  }
  int res = 0;
  if (name == "mesh100k")
    res = 316;  // 2·316·158 = 99,856 triangles
  else if (name == "mesh1m")
    res = 1000;  // 2·1000·500 = 1,000,000 triangles
  else {
    std::fprintf(stderr, "gl_bench: unknown scene \"%s\" (shine, mesh100k, mesh1m)\n",
                 name.c_str());
    std::exit(2);
  }
  const Material m(glm::vec3(0.85f, 0.25f, 0.15f), 0.1f, 0.5f, 0.5f, 0.8f, 0.0f);
  Mesh torus = makeTorus(1.5f, 0.6f, res);
  b.triangles = torus.triangleCount();
  b.scene.objects.push_back(Object::meshObject(std::move(torus), m));
  return b;
}

struct Stats {
  double median = 0, min = 0;
  int frames = 0;
};

Stats summarize(std::vector<double> ms) {
  Stats s;
  s.frames = static_cast<int>(ms.size());
  if (ms.empty()) return s;
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  s.median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  s.min = ms.front();
  return s;
}

// One way of drawing a frame: `prepare` (untimed: makes its context current, binds its
// framebuffer), then `frame`, timed up to the end of glFinish().
struct Variant {
  std::function<void()> prepare, frame;
};

double timeFrame(const Variant& v) {
  v.prepare();
  const auto t0 = Clock::now();
  v.frame();
  glFinish();
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Runs the variants interleaved (one frame of each per round, the order alternating from
// round to round) so that a change of machine load affects them alike; the number of rounds
// fits the time budget, between minFrames and maxFrames.
std::vector<Stats> measure(const std::vector<Variant>& variants, const Options& o) {
  const std::size_t k = variants.size();
  double round = 0;
  for (int w = 0; w < o.warmup; ++w) {
    round = 0;
    for (const auto& v : variants) round += timeFrame(v);
  }
  const double budget = o.budget * 1000.0 * static_cast<double>(k) / 3.0;  // budget per 3 variants
  const int rounds =
      std::clamp(static_cast<int>(budget / std::max(round, 1e-3)), o.minFrames, o.maxFrames);
  std::vector<std::vector<double>> ms(k);
  for (int r = 0; r < rounds; ++r)
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t i = (r % 2) ? k - 1 - j : j;
      ms[i].push_back(timeFrame(variants[i]));
    }
  std::vector<Stats> out;
  for (auto& m : ms) out.push_back(summarize(std::move(m)));
  return out;
}

// ---- minimal OpenGL 3.3: same programs, same buffers, uniforms set once ----

struct MinimalMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;
  void upload(const Mesh& m) {  // interleaved position + normal, uint indices
    std::vector<float> data;
    data.reserve(m.positions.size() * 6);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      const glm::vec3 p = m.positions[i], n = m.normals[i];
      data.insert(data.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ibo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(m.triangles.size() * sizeof(glm::uvec3)),
                 m.triangles.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    count = static_cast<GLsizei>(m.triangles.size() * 3);
  }
  ~MinimalMesh() {
    if (vao) glDeleteVertexArrays(1, &vao);
    if (vbo) glDeleteBuffers(1, &vbo);
    if (ibo) glDeleteBuffers(1, &ibo);
  }
};

GLint loc(GLuint p, const char* n) { return glGetUniformLocation(p, n); }

// Uniforms that hold for the whole frame, set once.
void setFrameUniforms(GLuint p, const Scene& s, const glm::mat4& clipFromWorld, bool perVertex) {
  glUseProgram(p);
  const Camera& c = s.camera;
  glUniformMatrix4fv(loc(p, "uClipFromWorld"), 1, GL_FALSE, glm::value_ptr(clipFromWorld));
  glUniform3fv(loc(p, "uEye"), 1, glm::value_ptr(c.position));
  glUniform1i(loc(p, "uModel"), static_cast<int>(s.model));
  glUniform1i(loc(p, "uComponents"), AllComponents);
  glUniform3fv(loc(p, "uSceneAmbient"), 1, glm::value_ptr(s.ambient));
  const glm::vec3 fwd = c.forward(), back = -fwd;
  glUniform3fv(loc(p, "uInfiniteViewer"), 1, glm::value_ptr(back));
  glUniform3fv(loc(p, "uForward"), 1, glm::value_ptr(fwd));
  glUniform1f(loc(p, "uNear"), c.near);
  glUniform1f(loc(p, "uFar"), c.far);
  std::vector<glm::vec3> lp, la, ld, ls;
  for (const PointLight& l : s.lights) {
    lp.push_back(l.position);
    la.push_back(l.ambient);
    ld.push_back(l.diffuse);
    ls.push_back(l.specular);
  }
  const GLsizei n = static_cast<GLsizei>(lp.size());
  glUniform1i(loc(p, "uNumLights"), n);
  if (n > 0) {
    glUniform3fv(loc(p, "uLightPos"), n, glm::value_ptr(lp[0]));
    glUniform3fv(loc(p, "uLightAmbient"), n, glm::value_ptr(la[0]));
    glUniform3fv(loc(p, "uLightDiffuse"), n, glm::value_ptr(ld[0]));
    glUniform3fv(loc(p, "uLightSpecular"), n, glm::value_ptr(ls[0]));
  }
  glUniform1i(loc(p, "uPerVertex"), perVertex ? 1 : 0);
}

// One object's uniform values, with their locations looked up beforehand.
struct ObjectUniforms {
  GLint color, ambi, diff, spec, shine, worldFromObject, normalFromObject, objectFromWorld;
  glm::vec3 c;
  float a, d, sp, sh;
  glm::mat4 M, inv;
  glm::mat3 N;

  ObjectUniforms(GLuint p, const Object& o) {
    color = loc(p, "uColor");
    ambi = loc(p, "uAmbi");
    diff = loc(p, "uDiff");
    spec = loc(p, "uSpec");
    shine = loc(p, "uShine");
    worldFromObject = loc(p, "uWorldFromObject");
    normalFromObject = loc(p, "uNormalFromObject");
    objectFromWorld = loc(p, "uObjectFromWorld");
    c = o.material.color;
    a = o.material.ambi;
    d = o.material.diff;
    sp = o.material.spec;
    sh = o.material.shine;
    M = o.worldFromObject;
    N = normalMatrix(M);
    inv = glm::mat4(glm::inverse(glm::dmat4(M)));
  }
  void set() const {
    glUniform3fv(color, 1, glm::value_ptr(c));
    glUniform1f(ambi, a);
    glUniform1f(diff, d);
    glUniform1f(spec, sp);
    glUniform1f(shine, sh);
    glUniformMatrix4fv(worldFromObject, 1, GL_FALSE, glm::value_ptr(M));
    glUniformMatrix3fv(normalFromObject, 1, GL_FALSE, glm::value_ptr(N));
    if (objectFromWorld >= 0) glUniformMatrix4fv(objectFromWorld, 1, GL_FALSE, glm::value_ptr(inv));
  }
};

// A fragment stage for Gouraud shading alone: not the renderer's (whose mesh_frag.glsl
// chooses per-vertex or per-pixel with a uniform branch), a diagnostic of what the branch
// costs on a SIMD software rasteriser.
const char* const kPassThroughFrag = R"(in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(illum_clamp_color(vColor), 1.0); }
)";

enum class MinimalMode {
  PerPixel,              // the renderer's programs, per pixel: meshes + sphere impostors
  PerPixelUniformModel,  // the same sources with the model a uniform (no ILLUM_FIXED_MODEL)
  PerVertexPassThrough,  // mesh_vert per vertex + kPassThroughFrag; spheres tessellated (32)
};

// The same frame as Renderer::draw for meshes and exact spheres (no overlays), with nothing
// but the GL calls a frame needs.
class MinimalGl {
 public:
  MinimalGl(const Scene& s, int w, int h, MinimalMode mode = MinimalMode::PerPixel)
      : width_(w), height_(h), bg_(s.background) {
    using namespace illum::gl;
    const bool pv = mode == MinimalMode::PerVertexPassThrough;
    const bool um = mode == MinimalMode::PerPixelUniformModel;
    // The renderer's programs: the same sources built for the scene's model
    // (ILLUM_FIXED_MODEL; in the diagnostic, the model a uniform, as before the renderer had
    // a program per model) and, per vertex, with ILLUM_PER_VERTEX.
    const std::string fixed =
        um ? std::string()
           : "#define ILLUM_FIXED_MODEL " + std::to_string(static_cast<int>(s.model)) + "\n";
    const std::string defs = fixed + (pv ? "#define ILLUM_PER_VERTEX 1\n" : "");
    const char* defines = defs.c_str();
    meshProgram_ =
        buildProgram("mesh", assembleStage(embedded::mesh_vert, true, defines),
                     assembleStage(pv ? kPassThroughFrag : embedded::mesh_frag, true, defines));
    sphereProgram_ =
        buildProgram("sphere", assembleStage(embedded::sphere_vert, true, fixed.c_str()),
                     assembleStage(embedded::sphere_frag, true, fixed.c_str()));
    const glm::mat4 clipFromWorld =
        s.camera.clipFromView(static_cast<float>(w) / static_cast<float>(h)) *
        s.camera.viewFromWorld();
    setFrameUniforms(meshProgram_, s, clipFromWorld, pv);
    setFrameUniforms(sphereProgram_, s, clipFromWorld, false);
    proxy_.upload(illum::gl::sphereProxy());  // the renderer's impostor proxy
    for (const Object& o : s.objects) {
      if (o.kind == Object::Kind::Mesh || pv) {
        if (o.kind == Object::Kind::Mesh) {
          Mesh m = o.mesh;
          m.computeNormalsIfMissing();
          meshes_.push_back(std::make_unique<MinimalMesh>());
          meshes_.back()->upload(m);
        } else {
          if (!sphere_) {
            sphere_ = std::make_unique<MinimalMesh>();
            sphere_->upload(makeSphere(1.0f, 32));
          }
          meshes_.push_back(nullptr);  // drawn with sphere_
        }
        meshUniforms_.emplace_back(meshProgram_, o);
      } else {
        glUseProgram(sphereProgram_);
        sphereUniforms_.emplace_back(sphereProgram_, o);
      }
    }
    // A single object per program: its uniforms too are set once.
    glUseProgram(meshProgram_);
    if (meshUniforms_.size() == 1) meshUniforms_[0].set();
    glUseProgram(sphereProgram_);
    if (sphereUniforms_.size() == 1) sphereUniforms_[0].set();
    glUseProgram(0);
  }
  ~MinimalGl() {
    glDeleteProgram(meshProgram_);
    glDeleteProgram(sphereProgram_);
  }
  void frame() const {
    glViewport(0, 0, width_, height_);
    glClearColor(bg_.r, bg_.g, bg_.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    if (!meshes_.empty()) {
      glUseProgram(meshProgram_);
      // The bench's meshes are solids seen from outside: back faces culled, as illum does.
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      for (std::size_t i = 0; i < meshes_.size(); ++i) {
        if (meshes_.size() > 1) meshUniforms_[i].set();
        const MinimalMesh& m = meshes_[i] ? *meshes_[i] : *sphere_;
        glBindVertexArray(m.vao);
        glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
      }
      glDisable(GL_CULL_FACE);
    }
    if (!sphereUniforms_.empty()) {
      glUseProgram(sphereProgram_);
      glEnable(GL_CULL_FACE);
      glCullFace(GL_FRONT);
      glBindVertexArray(proxy_.vao);
      for (const ObjectUniforms& u : sphereUniforms_) {
        if (sphereUniforms_.size() > 1) u.set();
        glDrawElements(GL_TRIANGLES, proxy_.count, GL_UNSIGNED_INT, nullptr);
      }
      glDisable(GL_CULL_FACE);
    }
  }

 private:
  int width_, height_;
  glm::vec3 bg_;
  GLuint meshProgram_ = 0, sphereProgram_ = 0;
  MinimalMesh proxy_;
  std::unique_ptr<MinimalMesh> sphere_;
  std::vector<std::unique_ptr<MinimalMesh>> meshes_;  // nullptr: a tessellated sphere
  std::vector<ObjectUniforms> meshUniforms_, sphereUniforms_;
};

// ---- immediate mode, fixed function, as libg3x programs draw ----

class ImmediateGl {
 public:
  // cull: back faces culled (GL_CULL_FACE, GL_BACK), as libg3x 6e's demos leave the state.
  ImmediateGl(const Scene& s, int w, int h, bool cull)
      : scene_(s), width_(w), height_(h), cull_(cull) {
    sphere_ = DoubleMesh(makeSphere(1.0f, 32));  // glutSolidSphere(1, 32, 16)
    for (const Object& o : s.objects)
      if (o.kind == Object::Kind::Mesh) {
        Mesh m = o.mesh;
        m.computeNormalsIfMissing();
        meshes_.emplace_back(m);
      }
    const float aspect = static_cast<float>(w) / static_cast<float>(h);
    projection_ = s.camera.clipFromView(aspect);  // gluPerspective(40, aspect, 1, 100)
    view_ = s.camera.viewFromWorld();             // gluLookAt(eye, target, up)
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    for (std::size_t i = 0; i < s.lights.size() && i < 8; ++i) {
      const PointLight& l = s.lights[i];
      const GLenum light = GL_LIGHT0 + static_cast<GLenum>(i);
      glEnable(light);
      const float a[4] = {l.ambient.r, l.ambient.g, l.ambient.b, 1.0f};
      const float d[4] = {l.diffuse.r, l.diffuse.g, l.diffuse.b, 1.0f};
      const float sp[4] = {l.specular.r, l.specular.g, l.specular.b, 1.0f};
      glLightfv(light, GL_AMBIENT, a);
      glLightfv(light, GL_DIFFUSE, d);
      glLightfv(light, GL_SPECULAR, sp);
    }
  }
  void frame() const {
    glViewport(0, 0, width_, height_);
    if (cull_) {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
    } else {
      glDisable(GL_CULL_FACE);
    }
    const glm::vec3 bg = scene_.background;
    glClearColor(bg.r, bg.g, bg.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(projection_));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(view_));
    for (std::size_t i = 0; i < scene_.lights.size() && i < 8; ++i) {  // positional, world space
      const glm::vec3 p = scene_.lights[i].position;
      const float pos[4] = {p.x, p.y, p.z, 1.0f};
      glLightfv(GL_LIGHT0 + static_cast<GLenum>(i), GL_POSITION, pos);
    }
    std::size_t meshIndex = 0;
    for (const Object& o : scene_.objects) {
      material(o.material);
      glPushMatrix();
      if (o.kind == Object::Kind::Sphere) {
        const glm::vec3 c(o.worldFromObject[3]);
        glTranslatef(c.x, c.y, c.z);
        const float r = glm::length(glm::vec3(o.worldFromObject[0]));
        if (r != 1.0f) glScalef(r, r, r);
        triangles(sphere_);
      } else {
        glMultMatrixf(glm::value_ptr(o.worldFromObject));
        triangles(meshes_[meshIndex++]);
      }
      glPopMatrix();
    }
  }

 private:
  // g3x_Material(col, ambi, diff, spec, shine, alpha): front and back.
  static void material(const Material& m) {
    const GlMaterial g = toGlMaterial(m);
    const float alpha = 1.0f - g.alpha;  // libg3x's pseudo-transparency 0 = opaque
    const float a[4] = {g.ambient.r, g.ambient.g, g.ambient.b, alpha};
    const float d[4] = {g.diffuse.r, g.diffuse.g, g.diffuse.b, alpha};
    const float s[4] = {g.specular.r, g.specular.g, g.specular.b, alpha};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, g.shininess);
  }
  // A mesh as course programs hold one: G3Xpoint / G3Xvector arrays of doubles.
  struct DoubleMesh {
    std::vector<glm::dvec3> positions, normals;
    std::vector<glm::uvec3> triangles;
    DoubleMesh() = default;
    explicit DoubleMesh(const Mesh& m)
        : positions(m.positions.begin(), m.positions.end()),
          normals(m.normals.begin(), m.normals.end()),
          triangles(m.triangles) {}
  };
  // One glBegin(GL_TRIANGLES) for the whole mesh and g3x_Normal3dv + g3x_Vertex3dv per
  // corner, as the course's sphere.c, cone.c and cylinder.c draw.
  static void triangles(const DoubleMesh& m) {
    glBegin(GL_TRIANGLES);
    for (const glm::uvec3& t : m.triangles)
      for (int k = 0; k < 3; ++k) {
        glNormal3dv(glm::value_ptr(m.normals[t[k]]));
        glVertex3dv(glm::value_ptr(m.positions[t[k]]));
      }
    glEnd();
  }

  const Scene& scene_;
  int width_, height_;
  bool cull_;
  DoubleMesh sphere_;
  std::vector<DoubleMesh> meshes_;
  glm::mat4 projection_, view_;
};

// ---- results ----

struct Row {
  std::string scene;
  std::size_t triangles = 0, sphereTriangles = 0, spheres = 0;
  Stats illum, minimal, illumPerVertex, minimalPerVertex, minimalUniformModel, immediate;
  Stats illumNoCull, immediateCull, illumNoCpu;
  std::size_t submitted = 0;      // mesh triangles illum handed to GL in a frame (CPU culling)
  bool software = false;          // illum saw a software rasteriser (CpuCulling::Auto culls)
  int culled = 0, meshDraws = 0;  // illum's draws that culled back faces, of its mesh draws
  double uploadPlain = 0, uploadSolids = 0;  // setScene ms without and with finding solids
  std::string check, checkPerVertex, checkUniformModel, checkNoCull, checkNoCpu;
  std::size_t coverIllum = 0, coverImmediate = 0;
};

std::size_t coverage(const Image& img, glm::vec3 bg) {
  std::size_t n = 0;
  for (const glm::vec3& p : img.pixels) n += (p != bg);
  return n;
}

std::string compareImages(const Image& a, const Image& b) {
  std::size_t differ = 0;
  float maxDiff = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const glm::vec3 d = glm::abs(a.pixels[i] - b.pixels[i]);
    const float m = std::max(d.x, std::max(d.y, d.z));
    if (m > 0) ++differ;
    maxDiff = std::max(maxDiff, m);
  }
  char buf[160];
  if (differ == 0)
    std::snprintf(buf, sizeof buf, "identical");
  else
    std::snprintf(buf, sizeof buf, "DIFFERENT: %zu pixels, max %.3g", differ, maxDiff);
  return buf;
}

std::string glString(GLenum e) {
  const char* s = reinterpret_cast<const char*>(glGetString(e));
  return s ? s : "?";
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string t; std::getline(in, t, ',');)
    if (!t.empty()) out.push_back(t);
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "gl_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--width")
      o.width = std::stoi(value());
    else if (a == "--height")
      o.height = std::stoi(value());
    else if (a == "--budget")
      o.budget = std::stod(value());
    else if (a == "--max-frames")
      o.maxFrames = std::stoi(value());
    else if (a == "--min-frames")
      o.minFrames = std::stoi(value());
    else if (a == "--scenes")
      o.scenes = split(value());
    else if (a == "--give-back-frame-memory")
      o.keepFrameMemory = false;
    else {
      std::fprintf(
          stderr,
          "usage: gl_bench [--width W] [--height H] [--budget SECONDS] [--max-frames N] "
          "[--min-frames N] [--scenes shine,mesh100k,mesh1m] [--give-back-frame-memory]\n");
      std::exit(a == "--help" || a == "-h" ? 0 : 2);
    }
  }
  o.maxFrames = std::max(1, o.maxFrames);
  o.minFrames = std::clamp(o.minFrames, 1, o.maxFrames);
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options opt = parse(argc, argv);
  // As the viewer and the program API do: without it, whether llvmpipe's per-frame memory is
  // faulted in again each frame depends on what the process freed before (2x on mesh1m).
  if (opt.keepFrameMemory) illum::gl::keepFrameMemory();
  std::vector<BenchScene> scenes;
  for (const std::string& n : opt.scenes) scenes.push_back(makeBenchScene(n));
  std::vector<Row> rows(scenes.size());
  std::string coreRenderer, coreVersion, compatVersion;

  try {
    // Two contexts side by side: core for illum and the minimal programs, compatibility for
    // immediate mode; every variant is timed in the same rounds, switching contexts untimed.
    auto core = illum::gl::createHeadlessContext(illum::gl::Profile::Core);
    coreRenderer = core->description();
    coreVersion = glString(GL_VERSION);
    auto compat = illum::gl::createHeadlessContext(illum::gl::Profile::Compatibility);
    compatVersion = glString(GL_VERSION);
    auto compatFb = std::make_unique<illum::gl::Framebuffer>(opt.width, opt.height);
    core->makeCurrent();
    auto coreFb = std::make_unique<illum::gl::Framebuffer>(opt.width, opt.height);
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const BenchScene& b = scenes[i];
      Row& row = rows[i];
      row.scene = b.name;
      row.triangles = b.triangles;
      row.sphereTriangles = b.sphereTriangles;
      for (const Object& o : b.scene.objects) row.spheres += o.kind == Object::Kind::Sphere;
      core->makeCurrent();
      auto renderer = std::make_unique<illum::gl::Renderer>();
      {  // the upload, with and without finding solids (boundsSolid), once each
        illum::gl::Renderer plain(false);
        auto t0 = Clock::now();
        plain.setScene(b.scene);
        glFinish();
        auto t1 = Clock::now();
        renderer->setScene(b.scene);
        glFinish();
        auto t2 = Clock::now();
        row.uploadPlain = std::chrono::duration<double, std::milli>(t1 - t0).count();
        row.uploadSolids = std::chrono::duration<double, std::milli>(t2 - t1).count();
      }
      auto minimal = std::make_unique<MinimalGl>(b.scene, opt.width, opt.height);
      auto minimalPv = std::make_unique<MinimalGl>(b.scene, opt.width, opt.height,
                                                   MinimalMode::PerVertexPassThrough);
      auto minimalUm = std::make_unique<MinimalGl>(b.scene, opt.width, opt.height,
                                                   MinimalMode::PerPixelUniformModel);
      compat->makeCurrent();
      glPushAttrib(GL_ALL_ATTRIB_BITS);
      ImmediateGl imm(b.scene, opt.width, opt.height, false);
      ImmediateGl immCull(b.scene, opt.width, opt.height, true);
      illum::gl::DrawOptions pp, pv, noCull, noCpu;
      pp.width = pv.width = noCull.width = noCpu.width = opt.width;
      pp.height = pv.height = noCull.height = noCpu.height = opt.height;
      pv.shading = illum::gl::Shading::PerVertex;
      // Without CPU culling: illum drawing exactly what the minimal program draws (overhead).
      noCpu.cpuCulling = illum::gl::CpuCulling::Never;
      // And without culling solids' back faces either.
      noCull.cullSolids = false;
      noCull.cpuCulling = illum::gl::CpuCulling::Never;
      const auto onCore = [&] {
        core->makeCurrent();
        coreFb->bind();
      };
      const auto onCompat = [&] {
        compat->makeCurrent();
        compatFb->bind();
      };
      const std::vector<Stats> st = measure({{onCore, [&] { renderer->draw(b.scene, pp); }},
                                             {onCore, [&] { minimal->frame(); }},
                                             {onCompat, [&] { imm.frame(); }},
                                             {onCore, [&] { renderer->draw(b.scene, pv); }},
                                             {onCore, [&] { minimalPv->frame(); }},
                                             {onCore, [&] { minimalUm->frame(); }},
                                             {onCore, [&] { renderer->draw(b.scene, noCull); }},
                                             {onCompat, [&] { immCull.frame(); }},
                                             {onCore, [&] { renderer->draw(b.scene, noCpu); }}},
                                            opt);
      row.illum = st[0];
      row.minimal = st[1];
      row.immediate = st[2];
      row.illumPerVertex = st[3];
      row.minimalPerVertex = st[4];
      row.minimalUniformModel = st[5];
      row.illumNoCull = st[6];
      row.immediateCull = st[7];
      row.illumNoCpu = st[8];

      // Light checks: the same pixels from illum and the minimal programs; immediate mode
      // covers about the same pixels (another model, Gouraud, tessellated spheres).
      onCompat();
      imm.frame();
      row.coverImmediate = coverage(compatFb->read(), b.scene.background);
      glPopAttrib();
      const GLenum err = glGetError();
      if (err != GL_NO_ERROR)
        std::fprintf(stderr, "gl_bench: GL error 0x%x in immediate mode\n", err);
      onCore();
      renderer->draw(b.scene, pp);
      row.culled = renderer->culledDraws();
      row.submitted = renderer->submittedTriangles();
      row.software = renderer->softwareRasterizer();
      for (const Object& o : b.scene.objects) row.meshDraws += o.kind == Object::Kind::Mesh;
      const Image a = coreFb->read();
      minimal->frame();
      row.check = compareImages(a, coreFb->read());
      minimalUm->frame();
      row.checkUniformModel = compareImages(a, coreFb->read());
      renderer->draw(b.scene, noCull);
      row.checkNoCull = compareImages(a, coreFb->read());
      renderer->draw(b.scene, noCpu);
      row.checkNoCpu = compareImages(a, coreFb->read());
      row.coverIllum = coverage(a, b.scene.background);
      renderer->draw(b.scene, pv);
      const Image apv = coreFb->read();
      minimalPv->frame();
      row.checkPerVertex = compareImages(apv, coreFb->read());
      if (glGetError() != GL_NO_ERROR)
        std::fprintf(stderr, "gl_bench: GL error in the core context\n");
      renderer.reset();
      minimal.reset();
      minimalPv.reset();
      minimalUm.reset();
      std::fprintf(stderr,
                   "%-9s illum %.2f (without CPU culling %.2f, %zu of %zu triangles handed to GL)  "
                   "minimal %.2f  immediate %.2f (culled %.2f)  illum without culling %.2f  "
                   "illum per-vertex %.2f  "
                   "pass-through per-vertex %.2f  model-uniform per-pixel %.2f ms (%d frames) "
                   "%s; per-vertex %s; model-uniform %s\n",
                   b.name.c_str(), row.illum.median, row.illumNoCpu.median, row.submitted,
                   row.triangles, row.minimal.median, row.immediate.median,
                   row.immediateCull.median, row.illumNoCull.median, row.illumPerVertex.median,
                   row.minimalPerVertex.median, row.minimalUniformModel.median, row.illum.frames,
                   row.check.c_str(), row.checkPerVertex.c_str(), row.checkUniformModel.c_str());
    }
    core->makeCurrent();
    coreFb.reset();
    compat->makeCurrent();
    compatFb.reset();
    // Both contexts share one EGL display, which the first destructor terminates.
    compat.reset();
    core.reset();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gl_bench: %s\n", e.what());
    return 1;
  }

  std::printf("GL_RENDERER: %s\n", coreRenderer.c_str());
  std::printf("core context: %s; compatibility context: %s\n", coreVersion.c_str(),
              compatVersion.c_str());
  std::printf(
      "%dx%d, each frame ends with glFinish(); medians after %d warm-up frames; all variants "
      "interleaved frame by frame (untimed context switches)\n\n",
      opt.width, opt.height, opt.warmup);
  std::printf(
      "| scene | triangles | illum median ms | illum without CPU culling, ms | minimal GL median "
      "ms | "
      "overhead (illum without CPU culling / minimal) | "
      "immediate-mode median ms | immediate / illum | immediate mode, back faces culled, ms | "
      "that / illum | frames | illum frame = minimal frame |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  bool allIdentical = true;
  for (const Row& r : rows) {
    const double overhead = 100.0 * (r.illumNoCpu.median - r.minimal.median) / r.minimal.median;
    std::string tri = std::to_string(r.triangles);
    if (r.spheres)
      tri =
          std::to_string(r.spheres) + " exact spheres (illum, minimal: " +
          std::to_string(illum::gl::sphereProxy().triangleCount() * r.spheres) +
          " impostor-proxy triangles; immediate: " + std::to_string(r.sphereTriangles * r.spheres) +
          ")";
    std::printf(
        "| %s | %s | %.2f | %.2f | %.2f | %+.1f %% | %.2f | %.2f | %.2f | %.2f | %d | %s |\n",
        r.scene.c_str(), tri.c_str(), r.illum.median, r.illumNoCpu.median, r.minimal.median,
        overhead, r.immediate.median, r.immediate.median / r.illum.median, r.immediateCull.median,
        r.immediateCull.median / r.illum.median, r.illum.frames, r.check.c_str());
    allIdentical = allIdentical && r.check == "identical" && r.checkNoCpu == "identical";
  }
  std::printf(
      "\nillum's CPU culling (DrawOptions::cpuCulling, Auto: on for meshes of 20,000 triangles or "
      "more on "
      "a software rasteriser), per pixel:\n\n");
  std::printf(
      "| scene | mesh triangles | handed to GL | illum without CPU culling, ms | illum, ms | "
      "speed-up | "
      "images |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---|\n");
  for (const Row& r : rows)
    std::printf("| %s | %zu | %zu%s | %.2f | %.2f | %.2f | %s |\n", r.scene.c_str(), r.triangles,
                r.submitted, r.software ? "" : " (not a software rasteriser)", r.illumNoCpu.median,
                r.illum.median, r.illumNoCpu.median / r.illum.median, r.checkNoCpu.c_str());
  std::printf(
      "\nillum's back-face culling of solids (DrawOptions::cullSolids), per pixel, both without "
      "CPU "
      "culling:\n\n");
  std::printf(
      "| scene | illum without culling, median ms | illum, median ms | speed-up | "
      "mesh draws culled | images | upload (setScene) ms, without / with finding solids |\n");
  std::printf("|---|---:|---:|---:|---:|---|---:|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %.2f | %.2f | %.2f | %d of %d | %s | %.1f / %.1f |\n", r.scene.c_str(),
                r.illumNoCull.median, r.illumNoCpu.median,
                r.illumNoCull.median / r.illumNoCpu.median, r.culled, r.meshDraws,
                r.checkNoCull.c_str(), r.uploadPlain, r.uploadSolids);
  }
  std::printf(
      "\nPer-vertex (Gouraud) shading, the like-for-like opponent of fixed-function immediate mode "
      "(exact spheres tessellated at 32, as immediate mode draws them):\n\n");
  std::printf(
      "| scene | illum per-vertex median ms | immediate / illum per-vertex | "
      "minimal per-vertex, pass-through fragment shader, median ms | "
      "illum per-vertex / pass-through | images |\n");
  std::printf("|---|---:|---:|---:|---:|---|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %s |\n", r.scene.c_str(),
                r.illumPerVertex.median, r.immediate.median / r.illumPerVertex.median,
                r.minimalPerVertex.median, r.illumPerVertex.median / r.minimalPerVertex.median,
                r.checkPerVertex.c_str());
    allIdentical = allIdentical && r.checkPerVertex == "identical";
  }
  std::printf(
      "\nPer pixel, the programs with the model a uniform instead of a constant (diagnostic):\n\n");
  std::printf(
      "| scene | illum median ms | minimal, model a uniform, median ms | "
      "model a uniform / illum | images |\n");
  std::printf("|---|---:|---:|---:|---|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %.2f | %.2f | %.2f | %s |\n", r.scene.c_str(), r.illum.median,
                r.minimalUniformModel.median, r.minimalUniformModel.median / r.illum.median,
                r.checkUniformModel.c_str());
    allIdentical = allIdentical && r.checkUniformModel == "identical";
  }
  std::printf(
      "\nmin ms (illum / minimal / immediate / immediate culled / illum per-vertex / pass-through "
      "per-vertex / illum without culling / illum without CPU culling):");
  for (const Row& r : rows)
    std::printf("  %s %.2f / %.2f / %.2f / %.2f / %.2f / %.2f / %.2f / %.2f", r.scene.c_str(),
                r.illum.min, r.minimal.min, r.immediate.min, r.immediateCull.min,
                r.illumPerVertex.min, r.minimalPerVertex.min, r.illumNoCull.min, r.illumNoCpu.min);
  std::printf("\ncovered pixels (illum / immediate):");
  for (const Row& r : rows)
    std::printf("  %s %zu / %zu", r.scene.c_str(), r.coverIllum, r.coverImmediate);
  std::printf("\nreadback check, illum frames vs minimal frames (per pixel and per vertex): %s\n",
              allIdentical ? "all identical" : "MISMATCH");
  return allIdentical ? 0 : 1;
}
