// The OpenGL renderer: meshes with per-pixel or per-vertex shading, exact spheres as
// ray-cast impostors, unlit overlays. Everything is uploaded once by setScene; a frame
// only sets uniforms and draws (on a software rasteriser it also sends, for each large mesh,
// the indices of the triangles that can give a pixel: screen_culling.h).

#include "illum/gl/renderer.h"

#include <epoxy/gl.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "illum/error.h"
#include "illum/gl/context.h"
#include "gl/mesh_topology.h"
#include "illum/overlay.h"
#include "illum/primitives.h"
#include "gl/screen_culling.h"
#include "illum/transform.h"
#include "gl/embedded_glsl.h"
#include "illum/gl/shader.h"

namespace illum::gl {

Shading parseShading(const std::string& name) {
  if (name == "per-pixel") return Shading::PerPixel;
  if (name == "per-vertex") return Shading::PerVertex;
  throw InputError("unknown shading \"" + name + "\"; expected per-pixel or per-vertex");
}

namespace {

constexpr int kMaxLights = 16;  // ILLUM_MAX_LIGHTS in lighting.glsl
constexpr std::size_t kCpuCullMinTriangles = 20000;  // CpuCulling::Auto's threshold
constexpr std::size_t kCullRange = 65536;            // triangles culled, then drawn, at a time

// Uniform locations of a lit program, looked up once.
struct LitProgram {
  GLuint id = 0;
  bool sphere = false;  // the impostor program (culls front faces)
  GLint clipFromWorld, worldFromObject, normalFromObject, objectFromWorld, forward,
      nearPlane, farPlane;
  GLint eye, model, components, sceneAmbient, infiniteViewer, numLights, lightPos, lightAmbient,
      lightDiffuse, lightSpecular, color, ambi, diff, spec, shine;

  void locate() {
    auto u = [this](const char* n) { return glGetUniformLocation(id, n); };
    clipFromWorld = u("uClipFromWorld");
    worldFromObject = u("uWorldFromObject");
    normalFromObject = u("uNormalFromObject");
    objectFromWorld = u("uObjectFromWorld");
    forward = u("uForward");
    nearPlane = u("uNear");
    farPlane = u("uFar");
    eye = u("uEye");
    model = u("uModel");
    components = u("uComponents");
    sceneAmbient = u("uSceneAmbient");
    infiniteViewer = u("uInfiniteViewer");
    numLights = u("uNumLights");
    lightPos = u("uLightPos");
    lightAmbient = u("uLightAmbient");
    lightDiffuse = u("uLightDiffuse");
    lightSpecular = u("uLightSpecular");
    color = u("uColor");
    ambi = u("uAmbi");
    diff = u("uDiff");
    spec = u("uSpec");
    shine = u("uShine");
  }
};

// One indexed triangle mesh in GPU buffers: interleaved position + normal.
struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei indexCount = 0;
  bool solid = false;     // boundsSolid: back faces may be culled from outside
  glm::vec3 lo{0.0f}, hi{0.0f};  // object-space bounding box
  // CPU culling (screen_culling.h): the geometry on the CPU, and a second index buffer and
  // vertex array for the triangles kept, both made at the first culled draw and reused.
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  std::vector<glm::uvec3> kept;        // range r's triangles kept from kept[r·kCullRange]
  std::vector<std::size_t> rangeKept;  // how many each range kept
  std::vector<std::size_t> rangeVertices;  // 1 + the largest vertex index of ranges 0..r
  ScreenCullScratch scratch;
  GLuint keptVao = 0, keptIbo = 0;

  void upload(const Mesh& m, bool findSolid) {
    solid = findSolid && boundsSolid(m);
    m.bounds(lo, hi);
    Mesh copy;
    const Mesh* src = &m;
    if (m.normals.size() != m.positions.size()) {
      copy = m;
      copy.computeNormalsIfMissing();
      src = &copy;
    }
    std::vector<float> data;
    data.reserve(src->positions.size() * 6);
    for (std::size_t i = 0; i < src->positions.size(); ++i) {
      const glm::vec3 p = src->positions[i], n = src->normals[i];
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
                 static_cast<GLsizeiptr>(src->triangles.size() * sizeof(glm::uvec3)),
                 src->triangles.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    indexCount = static_cast<GLsizei>(src->triangles.size() * 3);
    positions = src->positions;
    triangles = src->triangles;
  }
  void release() {
    if (vao) glDeleteVertexArrays(1, &vao);
    if (vbo) glDeleteBuffers(1, &vbo);
    if (ibo) glDeleteBuffers(1, &ibo);
    if (keptVao) glDeleteVertexArrays(1, &keptVao);
    if (keptIbo) glDeleteBuffers(1, &keptIbo);
    vao = vbo = ibo = keptVao = keptIbo = 0;
    solid = false;
    positions = {};
    triangles = {};
    kept = {};
    rangeKept = {};
    rangeVertices = {};
    scratch = {};
  }
  // Draws the triangles that can give a pixel under `o` (culled on the CPU); returns how
  // many were handed to GL. The triangles go range by range: while GL (a software
  // rasteriser's geometry stage, on this thread) draws one range, a TBB task culls the next.
  std::size_t drawKept(const ScreenCullOptions& o) {
    if (keptVao == 0) {  // first culled draw: the second index buffer, full size, once
      kept.resize(triangles.size());
      rangeKept.resize((triangles.size() + kCullRange - 1) / kCullRange);
      rangeVertices.assign(rangeKept.size(), 0);
      for (std::size_t t = 0; t < triangles.size(); ++t) {
        const glm::uvec3 v = triangles[t];
        std::size_t& top = rangeVertices[t / kCullRange];
        top = std::max<std::size_t>(top, std::max(v.x, std::max(v.y, v.z)) + std::size_t{1});
      }
      for (std::size_t r = 1; r < rangeVertices.size(); ++r)
        rangeVertices[r] = std::max(rangeVertices[r], rangeVertices[r - 1]);
      glGenVertexArrays(1, &keptVao);
      glGenBuffers(1, &keptIbo);
      glBindVertexArray(keptVao);
      glBindBuffer(GL_ARRAY_BUFFER, vbo);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, keptIbo);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(kept.size() * sizeof(glm::uvec3)),
                   nullptr, GL_STREAM_DRAW);
      glEnableVertexAttribArray(0);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                            reinterpret_cast<const void*>(3 * sizeof(float)));
    }
    // Range r needs the vertices below rangeVertices[r] (the largest index of ranges 0..r):
    // each task classifies those the ranges before did not, then culls its triangles. Where a
    // mesh's indices jump about, the first range classifies nearly all of them.
    const auto cull = [this, &o](std::size_t r) {
      classifyVertices(positions, o, scratch, r ? rangeVertices[r - 1] : 0, rangeVertices[r]);
      rangeKept[r] = keepTriangles(triangles, r * kCullRange, (r + 1) * kCullRange, o, scratch,
                                   kept.data() + r * kCullRange);
    };
    glBindVertexArray(keptVao);
    tbb::task_group next;
    cull(0);
    std::size_t total = 0;
    for (std::size_t r = 0; r < rangeKept.size(); ++r) {
      if (r + 1 < rangeKept.size()) next.run([&cull, r] { cull(r + 1); });
      if (const std::size_t n = rangeKept[r]) {
        const auto bytes = static_cast<GLintptr>(total * sizeof(glm::uvec3));
        glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, bytes, static_cast<GLsizeiptr>(n * sizeof(glm::uvec3)),
                        kept.data() + r * kCullRange);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(n * 3), GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(bytes));
        total += n;
      }
      next.wait();
    }
    return total;
  }
  void draw() const {
    glBindVertexArray(vao);
    glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
  }
};

}  // namespace

Mesh sphereProxy() {
  // A UV sphere's vertices lie on the unit sphere and it is convex; its faces' planes pass
  // inside the sphere, at least at distance d from the centre. Scaled by 1/d (and a hair
  // more) every face plane clears the sphere, so the polyhedron contains it.
  Mesh m = makeSphere(1.0f, 16);
  float d = 1.0f;
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 a = m.positions[t.x], b = m.positions[t.y], c = m.positions[t.z];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) < 1e-6f) continue;  // the poles' degenerate triangles
    d = std::min(d, glm::dot(glm::normalize(n), a));
  }
  for (glm::vec3& p : m.positions) p *= 1.001f / d;
  return m;
}

struct Renderer::Impl {
  // Meshes per pixel and per vertex are two programs (ILLUM_PER_VERTEX), not one with a
  // uniform branch, and each model has its own three programs (ILLUM_FIXED_MODEL, built the
  // first time the model is drawn): on a software rasteriser the branches not taken still
  // cost time (a fifth of the shine figure's frame for the model's).
  struct ModelPrograms {
    LitProgram meshPixel, meshVertex, sphere;
  };
  std::array<ModelPrograms, 4> programs{};  // by Model
  Model model = Model::Course;              // of the frame being drawn
  bool findSolids = true;
  // The frame model's programs, built if needed.
  ModelPrograms& current() {
    ModelPrograms& m = programs[static_cast<std::size_t>(model)];
    if (m.meshPixel.id == 0) build(m, model);
    return m;
  }
  // The mesh program of the current shading mode.
  LitProgram& mesh() {
    ModelPrograms& m = current();
    return options.shading == Shading::PerVertex ? m.meshVertex : m.meshPixel;
  }

  static void build(ModelPrograms& m, Model model) {
    const std::string fixed = "#define ILLUM_FIXED_MODEL " + std::to_string(static_cast<int>(model)) + "\n";
    const std::string perVertex = fixed + "#define ILLUM_PER_VERTEX 1\n";
    const std::string name = std::string(" (") + modelName(model) + ")";
    m.meshPixel.id = buildProgram("mesh" + name, assembleStage(embedded::mesh_vert, true, fixed.c_str()),
                                  assembleStage(embedded::mesh_frag, true, fixed.c_str()));
    m.meshPixel.locate();
    m.meshVertex.id = buildProgram("mesh per vertex" + name, assembleStage(embedded::mesh_vert, true, perVertex.c_str()),
                                   assembleStage(embedded::mesh_frag, true, perVertex.c_str()));
    m.meshVertex.locate();
    m.sphere.id = buildProgram("sphere" + name, assembleStage(embedded::sphere_vert, true, fixed.c_str()),
                               assembleStage(embedded::sphere_frag, true, fixed.c_str()));
    m.sphere.locate();
    m.sphere.sphere = true;
  }
  GLuint overlayProgram = 0;
  GLint overlayClip = -1, overlayPointSize = -1;
  GpuMesh proxy;         // impostor proxy of exact spheres (sphereProxy)
  GpuMesh gouraudSphere; // stands in for exact spheres in per-vertex mode
  int gouraudResolution = 0;
  std::vector<GpuMesh> meshes;            // uploaded meshes, indexed by MeshHandle::id
  std::vector<MeshHandle> sceneMeshes;    // setScene's handle per object (-1 for spheres)
  Overlay sceneOverlay;                   // the scene's own overlays, expanded by setScene
  DrawOptions options;                    // of the frame being drawn
  glm::mat4 clipFromWorld{1.0f};
  glm::vec3 eye{0.0f}, forward{0.0f, 0.0f, -1.0f};  // the frame's camera
  float nearPlane = 0.0f;
  int culled = 0;  // draws of this frame that culled back faces
  std::size_t submitted = 0;  // mesh triangles handed to GL this frame
  bool software = false;      // the context is a software rasteriser
  bool multisampled = false;  // the frame's framebuffer has sample buffers
  const LitProgram* bound = nullptr;      // the program in use
  GLuint overlayVao = 0, overlayVbo = 0;
  std::size_t overlayCapacity = 0;
  std::array<glm::vec3, kMaxLights> lp{}, la{}, ld{}, ls{};

  void setFrameUniforms(const LitProgram& p, const Scene& scene, const DrawOptions& o,
                        const glm::mat4& clipFromWorld) {
    glUseProgram(p.id);
    const Camera& cam = scene.camera;
    const Model model = o.model.value_or(scene.model);
    glUniformMatrix4fv(p.clipFromWorld, 1, GL_FALSE, glm::value_ptr(clipFromWorld));
    glUniform3fv(p.eye, 1, glm::value_ptr(cam.position));
    glUniform1i(p.model, static_cast<int>(model));
    glUniform1i(p.components, o.components);
    glUniform3fv(p.sceneAmbient, 1, glm::value_ptr(scene.ambient));
    const glm::vec3 fwd = cam.forward(), back = -fwd;
    glUniform3fv(p.infiniteViewer, 1, glm::value_ptr(back));
    glUniform3fv(p.forward, 1, glm::value_ptr(fwd));
    glUniform1f(p.nearPlane, cam.near);
    glUniform1f(p.farPlane, cam.far);
    const int n = static_cast<int>(scene.lights.size());
    for (int i = 0; i < n; ++i) {
      lp[i] = scene.lights[i].position;
      la[i] = scene.lights[i].ambient;
      ld[i] = scene.lights[i].diffuse;
      ls[i] = scene.lights[i].specular;
    }
    glUniform1i(p.numLights, n);
    if (n > 0) {
      glUniform3fv(p.lightPos, n, glm::value_ptr(lp[0]));
      glUniform3fv(p.lightAmbient, n, glm::value_ptr(la[0]));
      glUniform3fv(p.lightDiffuse, n, glm::value_ptr(ld[0]));
      glUniform3fv(p.lightSpecular, n, glm::value_ptr(ls[0]));
    }
  }

  // Binds a program, with its culling state: meshes two-sided, sphere proxies by back faces.
  void use(const LitProgram& p) {
    if (bound == &p) return;
    glUseProgram(p.id);
    if (p.sphere) {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_FRONT);
      // The proxy's back faces may lie beyond the far plane where the sphere does not: the
      // fragment shader clips by the true depth, so GL must not clip the proxy.
      glEnable(GL_DEPTH_CLAMP);
    } else {
      glDisable(GL_DEPTH_CLAMP);
      glDisable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      glFrontFace(GL_CCW);
    }
    bound = &p;
  }

  // Whether a mesh's back faces can be culled under M this frame: it bounds a solid, and its
  // whole bounding box lies beyond the near plane, so the eye is outside it and the near
  // plane does not open it (a ray from the eye then enters the solid at its first hit,
  // through a front face).
  bool cullable(const GpuMesh& mesh, const glm::mat4& M) const {
    if (!mesh.solid || !options.cullSolids || options.wireframe) return false;
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 c((k & 1) ? mesh.hi.x : mesh.lo.x, (k & 2) ? mesh.hi.y : mesh.lo.y,
                        (k & 4) ? mesh.hi.z : mesh.lo.z);
      if (!(glm::dot(glm::vec3(M * glm::vec4(c, 1.0f)) - eye, forward) > nearPlane)) return false;
    }
    return true;
  }

  // Whether this draw of `mesh` culls its triangles on the CPU first (DrawOptions::cpuCulling).
  bool cpuCulled(const GpuMesh& mesh) const {
    if (options.wireframe || multisampled || mesh.triangles.empty()) return false;
    switch (options.cpuCulling) {
      case CpuCulling::Always: return true;
      case CpuCulling::Never: return false;
      case CpuCulling::Auto: break;
    }
    return software && mesh.triangles.size() >= kCpuCullMinTriangles;
  }

  // Draws a mesh with the current mesh program, culling its back faces when that cannot
  // change a pixel (a mirroring M reverses the winding), and on the CPU first the
  // triangles that cannot give a pixel when cpuCulled says so.
  void drawLit(GpuMesh& mesh, const glm::mat4& M) {
    const bool back = cullable(mesh, M);
    const bool mirrored = glm::determinant(glm::mat3(M)) < 0.0f;
    if (back) {
      ++culled;
      glEnable(GL_CULL_FACE);
      glFrontFace(mirrored ? GL_CW : GL_CCW);
    }
    if (cpuCulled(mesh)) {
      ScreenCullOptions o;
      o.clipFromObject = clipFromWorld * M;
      glm::mat4 absC, absM;
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) {
          absC[c][k] = std::fabs(clipFromWorld[c][k]);
          absM[c][k] = std::fabs(M[c][k]);
        }
      o.clipFromObjectAbs = absC * absM;  // bounds the shader's rounding (screen_culling.h)
      o.width = options.width;
      o.height = options.height;
      o.cullWinding = back ? (mirrored ? -1 : 1) : 0;
      submitted += mesh.drawKept(o);
    } else {
      mesh.draw();
      submitted += mesh.triangles.size();
    }
    if (back) {
      glDisable(GL_CULL_FACE);
      glFrontFace(GL_CCW);
    }
  }

  void setObjectUniforms(const LitProgram& p, const Material& m, const glm::mat4& M) {
    glUniform3fv(p.color, 1, glm::value_ptr(m.color));
    glUniform1f(p.ambi, m.ambi);
    glUniform1f(p.diff, m.diff);
    glUniform1f(p.spec, m.spec);
    glUniform1f(p.shine, m.shine);
    glUniformMatrix4fv(p.worldFromObject, 1, GL_FALSE, glm::value_ptr(M));
    const glm::mat3 nm = normalMatrix(M);
    glUniformMatrix3fv(p.normalFromObject, 1, GL_FALSE, glm::value_ptr(nm));
    if (p.objectFromWorld >= 0) {
      const glm::mat4 inv = glm::mat4(glm::inverse(glm::dmat4(M)));
      glUniformMatrix4fv(p.objectFromWorld, 1, GL_FALSE, glm::value_ptr(inv));
    }
  }
};

Renderer::Renderer(bool findSolids) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.findSolids = findSolids;
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string name = renderer ? renderer : "";
  r.software = name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos ||
               name.find("SwiftShader") != std::string::npos;
  r.current();  // the default model's programs: a broken shader shows here
  r.overlayProgram = buildProgram("overlay", assembleStage(embedded::overlay_vert, false),
                                  assembleStage(embedded::overlay_frag, false));
  r.overlayClip = glGetUniformLocation(r.overlayProgram, "uClipFromWorld");
  r.overlayPointSize = glGetUniformLocation(r.overlayProgram, "uPointSize");
  r.proxy.upload(sphereProxy(), false);
  glGenVertexArrays(1, &r.overlayVao);
  glGenBuffers(1, &r.overlayVbo);
  glBindVertexArray(r.overlayVao);
  glBindBuffer(GL_ARRAY_BUFFER, r.overlayVbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<const void*>(sizeof(glm::vec3)));
  glBindVertexArray(0);
}

Renderer::~Renderer() {
  Impl& r = *impl_;
  for (GpuMesh& m : r.meshes) m.release();
  r.proxy.release();
  r.gouraudSphere.release();
  glDeleteBuffers(1, &r.overlayVbo);
  glDeleteVertexArrays(1, &r.overlayVao);
  for (const Impl::ModelPrograms& m : r.programs)
    for (GLuint id : {m.meshPixel.id, m.meshVertex.id, m.sphere.id})
      if (id) glDeleteProgram(id);
  glDeleteProgram(r.overlayProgram);
}

void Renderer::setScene(const Scene& scene) {
  Impl& r = *impl_;
  if (scene.lights.size() > static_cast<std::size_t>(kMaxLights))
    throw InputError("the OpenGL renderer draws at most " + std::to_string(kMaxLights) +
                     " lights; the scene has " + std::to_string(scene.lights.size()));
  for (MeshHandle h : r.sceneMeshes)
    if (h.id >= 0) releaseMesh(h);
  r.sceneMeshes.assign(scene.objects.size(), MeshHandle{});
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].kind == Object::Kind::Mesh && !scene.objects[i].mesh.triangles.empty())
      r.sceneMeshes[i] = uploadMesh(scene.objects[i].mesh);
  r.sceneOverlay = overlayGeometry(scene.overlays);
}

Renderer::MeshHandle Renderer::uploadMesh(const Mesh& mesh) {
  Impl& r = *impl_;
  int id = -1;
  for (std::size_t i = 0; i < r.meshes.size() && id < 0; ++i)
    if (r.meshes[i].vao == 0) id = static_cast<int>(i);
  if (id < 0) {
    id = static_cast<int>(r.meshes.size());
    r.meshes.emplace_back();
  }
  r.meshes[static_cast<std::size_t>(id)].upload(mesh, r.findSolids);
  return MeshHandle{id};
}

void Renderer::releaseMesh(MeshHandle h) {
  Impl& r = *impl_;
  if (h.id >= 0 && static_cast<std::size_t>(h.id) < r.meshes.size()) r.meshes[static_cast<std::size_t>(h.id)].release();
}

void Renderer::beginFrame(const Scene& frame, const DrawOptions& o) {
  Impl& r = *impl_;
  if (frame.lights.size() > static_cast<std::size_t>(kMaxLights))
    throw InputError("the OpenGL renderer draws at most " + std::to_string(kMaxLights) +
                     " lights; the scene has " + std::to_string(frame.lights.size()));
  r.options = o;
  const float aspect = static_cast<float>(o.width) / static_cast<float>(o.height);
  r.clipFromWorld = frame.camera.clipFromView(aspect) * frame.camera.viewFromWorld();
  r.eye = frame.camera.position;
  r.forward = frame.camera.forward();
  r.nearPlane = frame.camera.near;
  r.culled = 0;
  r.submitted = 0;
  GLint sampleBuffers = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &sampleBuffers);
  r.multisampled = sampleBuffers > 0;  // CPU culling assumes pixel-centre sampling
  glViewport(0, 0, o.width, o.height);
  glClearColor(frame.background.r, frame.background.g, frame.background.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glPolygonMode(GL_FRONT_AND_BACK, o.wireframe ? GL_LINE : GL_FILL);
  r.model = o.model.value_or(frame.model);
  Impl::ModelPrograms& progs = r.current();
  r.setFrameUniforms(progs.sphere, frame, o, r.clipFromWorld);
  r.setFrameUniforms(progs.meshVertex, frame, o, r.clipFromWorld);
  r.setFrameUniforms(progs.meshPixel, frame, o, r.clipFromWorld);  // leaves it bound
  r.bound = &progs.meshPixel;
  glDisable(GL_CULL_FACE);  // two-sided meshes: the side facing the viewer is lit (model.md §7)
  glDisable(GL_DEPTH_CLAMP);
}

void Renderer::drawMesh(MeshHandle h, const Material& m, const glm::mat4& worldFromObject) {
  Impl& r = *impl_;
  if (h.id < 0 || static_cast<std::size_t>(h.id) >= r.meshes.size()) return;
  GpuMesh& mesh = r.meshes[static_cast<std::size_t>(h.id)];
  if (mesh.indexCount == 0) return;
  r.use(r.mesh());
  r.setObjectUniforms(r.mesh(), m, worldFromObject);
  r.drawLit(mesh, worldFromObject);
}

int Renderer::culledDraws() const { return impl_->culled; }

std::size_t Renderer::submittedTriangles() const { return impl_->submitted; }

bool Renderer::softwareRasterizer() const { return impl_->software; }

void Renderer::setShading(Shading shading) {
  Impl& r = *impl_;
  r.options.shading = shading;  // the next draws use that mode's program
}

void Renderer::drawSphere(const Material& m, const glm::mat4& worldFromObject) {
  Impl& r = *impl_;
  if (r.options.shading == Shading::PerVertex || r.options.wireframe) {
    if (r.gouraudResolution != r.options.sphereResolution) {
      r.gouraudSphere.release();
      r.gouraudSphere.upload(makeSphere(1.0f, r.options.sphereResolution), r.findSolids);
      r.gouraudResolution = r.options.sphereResolution;
    }
    // Gouraud needs vertices, and a wireframe needs edges: a tessellated stand-in.
    r.use(r.mesh());
    r.setObjectUniforms(r.mesh(), m, worldFromObject);
    r.drawLit(r.gouraudSphere, worldFromObject);
    return;
  }
  // Per pixel: ray-cast in the fragment shader over the back faces of the bounding box
  // (front faces culled), writing the sphere's true depth.
  LitProgram& sphere = r.current().sphere;
  r.use(sphere);
  r.setObjectUniforms(sphere, m, worldFromObject);
  // A mirroring transform reverses the proxy's winding.
  glFrontFace(glm::determinant(glm::mat3(worldFromObject)) < 0.0f ? GL_CW : GL_CCW);
  r.proxy.draw();
}

void Renderer::endFrame() {
  Impl& r = *impl_;
  r.use(r.mesh());
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glBindVertexArray(0);
}

void Renderer::draw(const Scene& scene, const DrawOptions& o) {
  Impl& r = *impl_;
  if (r.sceneMeshes.size() != scene.objects.size())
    throw std::logic_error("Renderer::draw: call setScene after changing the scene's objects");
  beginFrame(scene, o);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].kind == Object::Kind::Mesh)
      drawMesh(r.sceneMeshes[i], scene.objects[i].material, scene.objects[i].worldFromObject);
  for (const Object& obj : scene.objects)
    if (obj.kind == Object::Kind::Sphere) drawSphere(obj.material, obj.worldFromObject);
  endFrame();
  drawOverlay(scene, r.sceneOverlay, o);
}

void Renderer::drawOverlay(const Scene& scene, const Overlay& ov, const DrawOptions& o) {
  Impl& r = *impl_;
  const std::size_t n = ov.lines.size() + ov.points.size();
  if (n == 0) return;
  const float aspect = static_cast<float>(o.width) / static_cast<float>(o.height);
  const glm::mat4 clipFromWorld = scene.camera.clipFromView(aspect) * scene.camera.viewFromWorld();
  glUseProgram(r.overlayProgram);
  glUniformMatrix4fv(r.overlayClip, 1, GL_FALSE, glm::value_ptr(clipFromWorld));
  glUniform1f(r.overlayPointSize, ov.pointSize);
  glBindVertexArray(r.overlayVao);
  glBindBuffer(GL_ARRAY_BUFFER, r.overlayVbo);
  const GLsizeiptr bytes = static_cast<GLsizeiptr>(n * sizeof(OverlayVertex));
  if (n > r.overlayCapacity) {  // grows only; a steady overlay never reallocates
    glBufferData(GL_ARRAY_BUFFER, bytes, nullptr, GL_DYNAMIC_DRAW);
    r.overlayCapacity = n;
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(ov.lines.size() * sizeof(OverlayVertex)),
                  ov.lines.data());
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(ov.lines.size() * sizeof(OverlayVertex)),
                  static_cast<GLsizeiptr>(ov.points.size() * sizeof(OverlayVertex)), ov.points.data());
  if (ov.onTop) glDisable(GL_DEPTH_TEST);
  else glEnable(GL_DEPTH_TEST), glDepthFunc(GL_LEQUAL);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(ov.lines.size()));
  glDrawArrays(GL_POINTS, static_cast<GLint>(ov.lines.size()), static_cast<GLsizei>(ov.points.size()));
  glDisable(GL_PROGRAM_POINT_SIZE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glBindVertexArray(0);
}

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                  " offscreen framebuffer");
}

Framebuffer::~Framebuffer() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_);
  glDeleteRenderbuffers(1, &depth_);
}

void Framebuffer::bind() { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }

Image Framebuffer::read() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  std::vector<float> rgba(static_cast<std::size_t>(width_) * height_ * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
  Image img(width_, height_);
  for (int y = 0; y < height_; ++y)  // OpenGL's row 0 is the bottom
    for (int x = 0; x < width_; ++x) {
      const float* p = &rgba[(static_cast<std::size_t>(height_ - 1 - y) * width_ + x) * 4];
      img.at(x, y) = glm::vec3(p[0], p[1], p[2]);
    }
  return img;
}

void Framebuffer::blitToWindow(int x, int y) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<std::string> glOmissions(const Scene& scene) {
  bool traced = scene.raytrace.shadows, detailed = false;
  for (const Object& obj : scene.objects) {
    traced = traced || obj.material.reflection > 0.0f || obj.material.transparency > 0.0f;
    detailed = detailed || obj.material.hasDetail();
  }
  std::vector<std::string> notes;
  if (traced) notes.push_back("the OpenGL renderer draws the local model only; shadows, mirrors and refraction need the CPU renderer");
  if (detailed) notes.push_back("the OpenGL renderer draws the materials' plain colours; textures, bump and normal maps need the CPU renderer");
  return notes;
}

Image renderGl(const Scene& scene, const RenderOptions& options, Shading shading) {
  if (options.width <= 0 || options.height <= 0)
    throw InputError("image size must be positive, got " + std::to_string(options.width) + "x" +
                     std::to_string(options.height));
  static std::unique_ptr<Context> context;
  static std::unique_ptr<Renderer> renderer;
  if (!context) context = createHeadlessContext();
  context->makeCurrent();
  if (!renderer) renderer = std::make_unique<Renderer>(false);  // one frame: no culling analysis
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (options.width > maxSize || options.height > maxSize)
    throw InputError("the OpenGL renderer draws at most " + std::to_string(maxSize) + " pixels a side");
  renderer->setScene(scene);
  Framebuffer fb(options.width, options.height);
  fb.bind();
  DrawOptions d;
  d.width = options.width;
  d.height = options.height;
  d.model = options.model;
  d.components = options.components;
  d.shading = shading;
  renderer->draw(scene, d);
  Image img = fb.read();
  renderer->setScene(Scene{});  // release the meshes' buffers
  return img;
}

}  // namespace illum::gl
