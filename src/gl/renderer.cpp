// The OpenGL renderer: meshes with per-pixel or per-vertex shading, exact spheres as
// ray-cast impostors, unlit overlays. Everything is uploaded once by setScene; a frame
// only sets uniforms and draws (on a software rasteriser it also sends, for each large mesh,
// the indices of the triangles that can give a pixel: screen_culling.h). The programs are in
// programs.cpp, the meshes' buffers in gpu_mesh.cpp, framebuffers in framebuffer.cpp and
// headless rendering in headless.cpp.

#include "illum/gl/renderer.h"

#include "illum/gl/gl_api.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "gl/embedded_glsl.h"
#include "gl/gpu_mesh.h"
#include "gl/programs.h"
#include "gl/screen_culling.h"
#include "illum/error.h"
#include "illum/gl/shader.h"
#include "illum/overlay.h"
#include "illum/primitives.h"
#include "illum/transform.h"

namespace illum::gl {

Shading parseShading(const std::string& name) {
  if (name == "per-pixel") return Shading::PerPixel;
  if (name == "per-vertex") return Shading::PerVertex;
  throw InputError("unknown shading \"" + name + "\"; expected per-pixel or per-vertex");
}

namespace {

#if defined(__EMSCRIPTEN__)
// OpenGL ES 3.0 (WebGL2) lacks depth clamping, polygon modes (a wireframe is drawn as the
// triangles' edges: GpuMesh::drawEdges) and GL_PROGRAM_POINT_SIZE (always on there); its
// glClearDepth takes a float.
constexpr bool kEdgesForWireframe = true;
// The background as to8bit rounds it (ILLUM_OUTPUT in shader.cpp: an 8-bit canvas).
float clearValue(float c) { return static_cast<float>(toByte(c)) / 255.0f; }
void depthClamp(bool) {}
void polygonLines(bool) {}
void programPointSize(bool) {}
void clearDepth(float d) { glClearDepthf(d); }
#else
constexpr bool kEdgesForWireframe = false;  // glPolygonMode(GL_LINE) does it
float clearValue(float c) { return c; }     // float framebuffers: to8bit rounds later
void depthClamp(bool on) { on ? glEnable(GL_DEPTH_CLAMP) : glDisable(GL_DEPTH_CLAMP); }
void polygonLines(bool on) { glPolygonMode(GL_FRONT_AND_BACK, on ? GL_LINE : GL_FILL); }
void programPointSize(bool on) {
  on ? glEnable(GL_PROGRAM_POINT_SIZE) : glDisable(GL_PROGRAM_POINT_SIZE);
}
void clearDepth(float d) { glClearDepth(d); }
#endif

constexpr int kMaxLights = glsl::ILLUM_MAX_LIGHTS;  // the shaders' light arrays (illumination.glsl)
constexpr std::size_t kCpuCullMinTriangles = 20000;  // CpuCulling::Auto's threshold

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
  std::array<ModelPrograms, glsl::ILLUM_MODEL_COUNT>
      programs{};               // by Model, each built the first time it is drawn (programs.h)
  Model model = Model::Course;  // of the frame being drawn
  bool findSolids = true;
  // The frame model's programs, built if needed.
  ModelPrograms& current() {
    ModelPrograms& m = programs[static_cast<std::size_t>(model)];
    if (m.meshPixel.id == 0) buildModelPrograms(m, model);
    return m;
  }
  // The mesh program of the current shading mode.
  LitProgram& mesh() {
    ModelPrograms& m = current();
    return options.shading == Shading::PerVertex ? m.meshVertex : m.meshPixel;
  }

  GLuint overlayProgram = 0;
  GLint overlayClip = -1, overlayPointSize = -1;
  GpuMesh proxy;          // impostor proxy of exact spheres (sphereProxy)
  GpuMesh gouraudSphere;  // stands in for exact spheres in per-vertex mode
  int gouraudResolution = 0;
  std::vector<GpuMesh> meshes;          // uploaded meshes, indexed by MeshHandle::id
  std::vector<MeshHandle> sceneMeshes;  // setScene's handle per object (-1 for spheres)
  Overlay sceneOverlay;                 // the scene's own overlays, expanded by setScene
  DrawOptions options;                  // of the frame being drawn
  glm::mat4 clipFromWorld{1.0f};
  glm::vec3 eye{0.0f}, forward{0.0f, 0.0f, -1.0f};  // the frame's camera
  float nearPlane = 0.0f;
  int culled = 0;                     // draws of this frame that culled back faces
  std::size_t submitted = 0;          // mesh triangles handed to GL this frame
  bool software = false;              // the context is a software rasteriser
  bool multisampled = false;          // the frame's framebuffer has sample buffers
  const LitProgram* bound = nullptr;  // the program in use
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
      // fragment shader clips by the true depth, so GL must not clip the proxy. (WebGL2
      // has no depth clamp: there a sphere reaching past the far plane loses what lies
      // beyond; docs/web.md.)
      depthClamp(true);
    } else {
      depthClamp(false);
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
      case CpuCulling::Always:
        return true;
      case CpuCulling::Never:
        return false;
      case CpuCulling::Auto:
        break;
    }
    return software && mesh.triangles.size() >= kCpuCullMinTriangles;
  }

  // Draws a mesh with the current mesh program, culling its back faces when that cannot
  // change a pixel (a mirroring M reverses the winding), and on the CPU first the
  // triangles that cannot give a pixel when cpuCulled says so.
  void drawLit(GpuMesh& mesh, const glm::mat4& M) {
    if (kEdgesForWireframe && options.wireframe) {
      mesh.drawEdges();
      submitted += mesh.triangles.size();
      return;
    }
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
  r.software = name.find("llvmpipe") != std::string::npos ||
               name.find("softpipe") != std::string::npos ||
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
  for (const ModelPrograms& m : r.programs) releaseModelPrograms(m);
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
  if (h.id >= 0 && static_cast<std::size_t>(h.id) < r.meshes.size())
    r.meshes[static_cast<std::size_t>(h.id)].release();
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
  glClearColor(clearValue(frame.background.r), clearValue(frame.background.g),
               clearValue(frame.background.b), 1.0f);
  clearDepth(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  polygonLines(o.wireframe);
  r.model = o.model.value_or(frame.model);
  ModelPrograms& progs = r.current();
  r.setFrameUniforms(progs.sphere, frame, o, r.clipFromWorld);
  r.setFrameUniforms(progs.meshVertex, frame, o, r.clipFromWorld);
  r.setFrameUniforms(progs.meshPixel, frame, o, r.clipFromWorld);  // leaves it bound
  r.bound = &progs.meshPixel;
  glDisable(GL_CULL_FACE);  // two-sided meshes: the side facing the viewer is lit (model.md §7)
  depthClamp(false);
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
  polygonLines(false);
  glBindVertexArray(0);
}

void Renderer::draw(const Scene& scene, const DrawOptions& o) {
  Impl& r = *impl_;
  assert(r.sceneMeshes.size() == scene.objects.size() &&
         "Renderer::draw: call setScene after changing the scene's objects");
  beginFrame(scene, o);
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].kind == Object::Kind::Mesh && i < r.sceneMeshes.size())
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
  // Empty parts are skipped: WebGL2 reads a zero length as "all of the source" (the whole
  // WebAssembly heap under emscripten) and refuses the call.
  if (!ov.lines.empty())
    glBufferSubData(GL_ARRAY_BUFFER, 0,
                    static_cast<GLsizeiptr>(ov.lines.size() * sizeof(OverlayVertex)),
                    ov.lines.data());
  if (!ov.points.empty())
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(ov.lines.size() * sizeof(OverlayVertex)),
                    static_cast<GLsizeiptr>(ov.points.size() * sizeof(OverlayVertex)),
                    ov.points.data());
  if (ov.onTop)
    glDisable(GL_DEPTH_TEST);
  else
    glEnable(GL_DEPTH_TEST), glDepthFunc(GL_LEQUAL);
  programPointSize(true);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(ov.lines.size()));
  glDrawArrays(GL_POINTS, static_cast<GLint>(ov.lines.size()),
               static_cast<GLsizei>(ov.points.size()));
  programPointSize(false);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glBindVertexArray(0);
}

std::vector<std::string> glOmissions(const Scene& scene) {
  bool traced = scene.raytrace.shadows, detailed = false;
  for (const Object& obj : scene.objects) {
    traced = traced || obj.material.reflection > 0.0f || obj.material.transparency > 0.0f;
    detailed = detailed || obj.material.hasDetail();
  }
  std::vector<std::string> notes;
  if (traced)
    notes.push_back(
        "the OpenGL renderer draws the local model only; shadows, mirrors and refraction need the "
        "CPU renderer");
  if (detailed)
    notes.push_back(
        "the OpenGL renderer draws the materials' plain colours; textures, bump and normal maps "
        "need the CPU renderer");
  return notes;
}

}  // namespace illum::gl
