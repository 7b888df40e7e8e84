// The OpenGL renderer against the CPU renderer and the C++ evaluation of the shared formulas,
// headless through EGL (Mesa's llvmpipe on a machine without a GPU).

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <thread>

#include "gl/mesh_topology.h"
#include "illum/cpu/render.h"
#include "illum/gl/context.h"
#include "illum/gl/headless.h"
#include "illum/gl/renderer.h"
#include "illum/gl/shader.h"
#include "illum/io/scene_files.h"
#include "illum/primitives.h"
#include "illum/scene_file.h"
#include "illum/shading/shading.h"

using namespace illum;

namespace {

// Compares two images: fraction of pixels whose channels all differ by at most `tol`/255.
double fractionWithin(const Image8& a, const Image8& b, int tol, int* worst = nullptr) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  int ok = 0, w = 0;
  const int n = a.width * a.height;
  for (int p = 0; p < n; ++p) {
    int d = 0;
    for (int k = 0; k < 3; ++k)
      d = std::max(d, std::abs(int(a.rgb[p * 3 + k]) - int(b.rgb[p * 3 + k])));
    ok += d <= tol;
    w = std::max(w, d);
  }
  if (worst) *worst = w;
  return double(ok) / n;
}

// How many pixels of two images of one size differ.
std::size_t differingPixels(const Image8& a, const Image8& b) {
  EXPECT_EQ(a.rgb.size(), b.rgb.size());
  std::size_t n = 0;
  for (std::size_t p = 0; p + 2 < a.rgb.size() && p + 2 < b.rgb.size(); p += 3)
    n += a.rgb[p] != b.rgb[p] || a.rgb[p + 1] != b.rgb[p + 1] || a.rgb[p + 2] != b.rgb[p + 2];
  return n;
}

// One headless context and renderer for the whole test program, which draws many pictures.
gl::HeadlessRenderer& headless() {
  static gl::HeadlessRenderer h;
  return h;
}

void expectGlMatchesCpu(const Scene& s, int w, int h, std::optional<Model> model = {}) {
  RenderOptions o(w, h);
  o.model = model;
  const Image8 cpu = to8bit(render(s, o));
  const Image8 gpu = to8bit(headless().render(s, o));
  int worst = 0;
  const double f = fractionWithin(cpu, gpu, 3, &worst);
  EXPECT_GE(f, 0.99) << "worst " << worst;
}

const char* kScenes[] = {"scenes/sphere.json", "scenes/primitives.json", "scenes/two-lights.json",
                         "scenes/decompose.json", "scenes/overlays.json"};

}  // namespace

TEST(GlParity, SharedFormulasEvaluatedByGlslEqualTheCpp) {
  // A fragment shader evaluates illum_specular / illum_diffuse over a grid of
  // (N·w, −u·w_r, shine) in the same configuration as the C++ below.
  headless().makeCurrent();  // the tests' shared headless context
  const char* body = R"(
    out vec4 fragColor;
    uniform int uModel;
    void main() {
      float nw = (floor(gl_FragCoord.x) + 0.5) / 32.0;         // cos of incidence in (0,1)
      float rv = (floor(gl_FragCoord.y) + 0.5) / 32.0 * 2.0 - 1.0;  // -u.w_r in (-1,1)
      float shine = 0.99 * (float(int(floor(gl_FragCoord.x)) % 4) + 0.5) / 4.0;
      vec3 N = vec3(0.0, 0.0, 1.0);
      vec3 w = vec3(sqrt(1.0 - nw * nw), 0.0, nw);
      vec3 wr = illum_mirror(N, w);
      // v at angle acos(rv) from w_r, in the plane of w_r and y.
      vec3 side = vec3(0.0, 1.0, 0.0);
      vec3 v = rv * wr + sqrt(max(0.0, 1.0 - rv * rv)) * side;
      vec3 s = illum_specular(uModel, N, w, v, vec3(0.3, 0.6, 0.9), 0.8, shine, vec3(1.0));
      vec3 d = illum_diffuse(N, w, vec3(0.3, 0.6, 0.9), 0.7, vec3(1.0));
      fragColor = vec4(s.x, s.z, d.y, 1.0);
    })";
  const char* vert = R"(
    void main() {
      vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
      gl_Position = vec4(p, 0.0, 1.0);
    })";
  const GLuint prog =
      gl::buildProgram("parity", gl::assembleStage(vert, false), gl::assembleStage(body, false));
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  for (int model = 0; model < 4; ++model) {
    gl::Framebuffer fb(32, 32);
    fb.bind();
    glViewport(0, 0, 32, 32);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(prog);
    glUniform1i(glGetUniformLocation(prog, "uModel"), model);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    const Image img = fb.read();
    double worst = 0.0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const float nw = (x + 0.5f) / 32.0f, rv = (y + 0.5f) / 32.0f * 2.0f - 1.0f;
        const float shine = 0.99f * ((x % 4) + 0.5f) / 4.0f;
        const glm::vec3 N(0, 0, 1), w(std::sqrt(1 - nw * nw), 0, nw);
        const glm::vec3 wr = glsl::illum_mirror(N, w);
        const glm::vec3 v = rv * wr + std::sqrt(std::max(0.0f, 1 - rv * rv)) * glm::vec3(0, 1, 0);
        const glm::vec3 col(0.3f, 0.6f, 0.9f);
        const glm::vec3 s = glsl::illum_specular(model, N, w, v, col, 0.8f, shine, glm::vec3(1));
        const glm::vec3 d = glsl::illum_diffuse(N, w, col, 0.7f, glm::vec3(1));
        const glm::vec3 g = img.at(x, 31 - y);  // read() puts row 0 at the top
        worst = std::max({worst, double(std::abs(g.x - s.x)), double(std::abs(g.y - s.z)),
                          double(std::abs(g.z - d.y))});
      }
    EXPECT_LT(worst, 1e-4) << "model " << model;
  }
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(prog);
}

TEST(GlParity, ReferenceScenesEqualTheCpuImage) {
  for (const char* name : kScenes) {
    SCOPED_TRACE(name);
    const Scene s = loadScene(std::string(ILLUM_SOURCE_DIR) + "/" + name);
    expectGlMatchesCpu(s, 320, 240);
  }
}

TEST(GlParity, EveryModelEqualsTheCpuImage) {
  const Scene s = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/primitives.json");
  for (Model m : {Model::Course, Model::OpenGL, Model::Phong, Model::BlinnPhong}) {
    SCOPED_TRACE(modelName(m));
    expectGlMatchesCpu(s, 240, 180, m);
  }
}

TEST(GlParity, TransformedSpheresNearPlaneAndManyLights) {
  Scene s;
  s.camera.position = glm::vec3(2.0f, -3.0f, 1.0f);
  s.camera.near = 2.5f;  // cuts into the first ellipsoid: its inside shows
  Object e = Object::sphere(glm::vec3(0.0f), 1.0f,
                            Material(glm::vec3(0.9f, 0.5f, 0.2f), 0.1f, 0.6f, 0.5f, 0.7f));
  e.worldFromObject = glm::mat4(glm::vec4(1.5f, 0, 0, 0), glm::vec4(0, 0.7f, 0.3f, 0),
                                glm::vec4(0, 0, 1.0f, 0), glm::vec4(0, 0, 0, 1));
  s.objects.push_back(e);
  s.objects.push_back(Object::sphere(glm::vec3(-1.5f, 2.0f, 0.5f), 0.8f, Material()));
  s.lights.clear();
  for (int i = 0; i < 8; ++i) {  // at least 8 lights
    PointLight l;
    l.position = glm::vec3(4.0f * std::cos(i * 0.8f), 4.0f * std::sin(i * 0.8f), 2.0f + i * 0.3f);
    l.diffuse = l.specular = glm::vec3(0.15f + 0.05f * i, 0.2f, 0.25f);
    s.lights.push_back(l);
  }
  expectGlMatchesCpu(s, 200, 150);
}

TEST(GlParity, PerVertexDiffersFromPerPixelWhereTheoryPredicts) {
  // A coarse sphere (12 segments) with a sharp highlight: Gouraud interpolation between
  // vertices cannot reproduce a highlight smaller than a facet, so the two differ there;
  // far from the highlight, on a diffuse-only material, they nearly agree.
  Scene s;
  Object coarse = Object::meshObject(
      makeSphere(1.0f, 12), Material(glm::vec3(0.2f, 0.4f, 0.9f), 0.1f, 0.6f, 0.8f, 0.95f));
  s.objects.push_back(coarse);
  const RenderOptions o(160, 120);
  const Image8 pix = to8bit(headless().render(s, o, gl::Shading::PerPixel));
  const Image8 ver = to8bit(headless().render(s, o, gl::Shading::PerVertex));
  // At the image centre the ray meets the sphere where N, w and v coincide: the per-pixel
  // highlight is at its peak there; Gouraud only sees it at vertices.
  const int cx = 80, cy = 60;
  int dmax = 0;
  for (int k = 0; k < 3; ++k)
    dmax = std::max(dmax, std::abs(pix.at(cx, cy)[k] - ver.at(cx, cy)[k]));
  EXPECT_GT(dmax, 20) << "the highlight should differ strongly between the two modes";
  // Per-pixel equals the CPU renderer on the same coarse mesh.
  EXPECT_GE(fractionWithin(pix, to8bit(render(s, o)), 3), 0.99);
  // A diffuse-only material: per-vertex stays close to per-pixel everywhere but at facet edges.
  s.objects[0].material = Material(glm::vec3(0.2f, 0.4f, 0.9f), 0.1f, 0.8f, 0.0f, 0.5f);
  const Image8 pd = to8bit(headless().render(s, o, gl::Shading::PerPixel));
  const Image8 vd = to8bit(headless().render(s, o, gl::Shading::PerVertex));
  EXPECT_GE(fractionWithin(pd, vd, 12), 0.98);
}

TEST(GlErrors, BrokenShaderGivesAOneLineErrorWithTheDriverLog) {
  headless().makeCurrent();
  try {
    gl::buildProgram(
        "broken", gl::assembleStage("void main() { gl_Position = vec4(undefinedThing); }", false),
        gl::assembleStage("out vec4 c; void main() { c = vec4(1.0); }", false));
    FAIL() << "a broken shader must throw";
  } catch (const gl::GlError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("shader \"broken\" (vertex) does not compile"), std::string::npos) << m;
    EXPECT_NE(m.find("undefinedThing"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(GlHeadless, EachRendererOwnsItsContext) {
  // renderGl makes a context for its one picture and releases it: the pixels are those of a
  // renderer kept for many, and the kept one goes on working after the other's context ends.
  const Scene s = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/primitives.json");
  const RenderOptions o(96, 72);
  const Image8 kept = to8bit(headless().render(s, o));
  EXPECT_EQ(differingPixels(kept, to8bit(gl::renderGl(s, o))), 0u);
  {
    gl::HeadlessRenderer other;
    EXPECT_EQ(differingPixels(kept, to8bit(other.render(s, o))), 0u);
    EXPECT_EQ(differingPixels(kept, to8bit(headless().render(s, o))), 0u);  // both alive
  }
  EXPECT_EQ(differingPixels(kept, to8bit(headless().render(s, o))), 0u);
  // One object per thread: two threads drawing at once give the same pixels.
  Image8 a, b;
  std::thread t1([&] { a = to8bit(gl::HeadlessRenderer().render(s, o)); });
  std::thread t2([&] { b = to8bit(gl::HeadlessRenderer().render(s, o, gl::Shading::PerVertex)); });
  t1.join();
  t2.join();
  EXPECT_EQ(differingPixels(kept, a), 0u);
  EXPECT_EQ(differingPixels(to8bit(headless().render(s, o, gl::Shading::PerVertex)), b), 0u);
}

TEST(GlErrors, ForcingAMissingPlatformIsAClearError) {
  setenv("ILLUM_EGL_PLATFORM", "bogus", 1);
  try {
    gl::createHeadlessContext();
    FAIL();
  } catch (const gl::GlError& e) {
    EXPECT_NE(std::string(e.what()).find("ILLUM_EGL_PLATFORM"), std::string::npos);
  }
  unsetenv("ILLUM_EGL_PLATFORM");
}

namespace {

// Draws a scene with options d into a d.width x d.height framebuffer and reads it back.
Image drawOnce(gl::Renderer& r, const Scene& s, const gl::DrawOptions& d) {
  gl::Framebuffer fb(d.width, d.height);
  fb.bind();
  r.draw(s, d);
  return fb.read();
}

// Draws a scene with a renderer that finds solids, culling or not, and reads it back.
Image drawWith(gl::Renderer& r, const Scene& s, int w, int h, bool cull, bool wireframe = false,
               int* culled = nullptr) {
  gl::DrawOptions d;
  d.width = w;
  d.height = h;
  d.cullSolids = cull;
  d.wireframe = wireframe;
  const Image img = drawOnce(r, s, d);
  if (culled) *culled = r.culledDraws();
  return img;
}

}  // namespace

TEST(GlCulling, SolidsSeenFromOutsideAreCulledWithTheSamePixels) {
  headless().makeCurrent();  // the tests' shared headless context
  Scene s;
  const Material red(glm::vec3(0.85f, 0.25f, 0.15f), 0.1f, 0.5f, 0.5f, 0.8f);
  s.objects.push_back(Object::meshObject(makeTorus(1.5f, 0.6f, 64), red));
  Object cube = Object::meshObject(makeCube(1.0f, 2),
                                   Material(glm::vec3(0.2f, 0.6f, 0.9f), 0.1f, 0.6f, 0.4f, 0.6f));
  // A mirroring placement reverses the winding on screen: culling must follow it.
  cube.worldFromObject = glm::mat4(glm::vec4(-1.2f, 0, 0, 0), glm::vec4(0, 0.8f, 0.2f, 0),
                                   glm::vec4(0, 0, 1.0f, 0), glm::vec4(0.5f, -2.0f, 1.0f, 1));
  s.objects.push_back(cube);
  s.objects.push_back(Object::meshObject(makePlane(6.0f, 1), red));  // open: never culled
  s.objects.back().worldFromObject[3] = glm::vec4(0, 0, -1.5f, 1);
  gl::Renderer r;
  r.setScene(s);
  int culled = -1;
  const Image8 on = to8bit(drawWith(r, s, 240, 180, true, false, &culled));
  EXPECT_EQ(culled, 2);  // the torus and the cube
  const Image8 off = to8bit(drawWith(r, s, 240, 180, false, false, &culled));
  EXPECT_EQ(culled, 0);
  // Same pixels; at most a silhouette pixel where a back face won a depth tie.
  EXPECT_LE(differingPixels(on, off), 3u);
  EXPECT_GE(fractionWithin(on, to8bit(render(s, RenderOptions(240, 180))), 3), 0.99);
  drawWith(r, s, 240, 180, true, true, &culled);
  EXPECT_EQ(culled, 0) << "a wireframe shows the back edges";
}

TEST(GlCulling, NotFromInsideASolidNorWhereTheNearPlaneOpensIt) {
  headless().makeCurrent();
  Scene s;
  // A big sphere around the camera: only its inside (back faces) can be seen.
  s.objects.push_back(Object::meshObject(
      makeSphere(20.0f, 48), Material(glm::vec3(0.3f, 0.7f, 0.4f), 0.2f, 0.6f, 0.3f, 0.5f)));
  s.objects.push_back(Object::meshObject(makeTorus(1.5f, 0.6f, 48), Material()));
  gl::Renderer r;
  r.setScene(s);
  int culled = -1;
  const Image8 inside = to8bit(drawWith(r, s, 160, 120, true, false, &culled));
  EXPECT_EQ(culled, 1);  // the torus only
  EXPECT_EQ(differingPixels(inside, to8bit(drawWith(r, s, 160, 120, false))), 0u);
  EXPECT_GE(fractionWithin(inside, to8bit(render(s, RenderOptions(160, 120))), 3), 0.99);
  // The near plane cuts into the torus: its inside shows through the cut.
  s.objects.pop_back();
  s.objects[0] = Object::meshObject(makeTorus(1.5f, 0.6f, 48), Material());
  s.camera.near = 7.8f;  // the camera is 8.66 from the centre
  r.setScene(s);
  const Image8 cut = to8bit(drawWith(r, s, 160, 120, true, false, &culled));
  EXPECT_EQ(culled, 0);
  EXPECT_GE(fractionWithin(cut, to8bit(render(s, RenderOptions(160, 120))), 3), 0.99);
  // Without finding solids nothing is culled.
  gl::Renderer plain(false);
  s.camera.near = 1.0f;
  plain.setScene(s);
  drawWith(plain, s, 160, 120, true, false, &culled);
  EXPECT_EQ(culled, 0);
}

namespace {

// Draws with the given CPU culling (and shading) and reads back; `submitted` gets the mesh
// triangles handed to GL.
Image8 drawCpuCulled(gl::Renderer& r, const Scene& s, int w, int h, gl::CpuCulling c,
                     std::size_t* submitted = nullptr, gl::Shading shading = gl::Shading::PerPixel,
                     bool wireframe = false) {
  gl::DrawOptions d;
  d.width = w;
  d.height = h;
  d.cpuCulling = c;
  d.shading = shading;
  d.wireframe = wireframe;
  const Image img = drawOnce(r, s, d);
  if (submitted) *submitted = r.submittedTriangles();
  return to8bit(img);
}

std::size_t meshTriangles(const Scene& s) {
  std::size_t n = 0;
  for (const Object& o : s.objects) n += o.kind == Object::Kind::Mesh ? o.mesh.triangleCount() : 0;
  return n;
}

}  // namespace

TEST(GlCulling, CpuCullingDropsTrianglesButNoPixel) {
  headless().makeCurrent();
  Scene s;
  const Material red(glm::vec3(0.85f, 0.25f, 0.15f), 0.1f, 0.5f, 0.5f, 0.8f);
  s.objects.push_back(
      Object::meshObject(makeTorus(1.5f, 0.6f, 300), red));  // 90,000 small triangles
  Object cube = Object::meshObject(makeCube(1.0f, 40),
                                   Material(glm::vec3(0.2f, 0.6f, 0.9f), 0.1f, 0.6f, 0.4f, 0.6f));
  cube.worldFromObject =
      glm::mat4(glm::vec4(-1.2f, 0, 0, 0), glm::vec4(0, 0.8f, 0.2f, 0), glm::vec4(0, 0, 1.0f, 0),
                glm::vec4(0.5f, -2.0f, 1.0f, 1));  // mirroring
  s.objects.push_back(cube);
  Object plane =
      Object::meshObject(makePlane(6.0f, 120), red);  // open: two-sided, seen at a grazing angle
  plane.worldFromObject =
      glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0.15f, 0.99f, 0),
                glm::vec4(0, -0.99f, 0.15f, 0), glm::vec4(-1.0f, 1.0f, -1.5f, 1));
  s.objects.push_back(plane);
  gl::Renderer r;
  r.setScene(s);
  const std::size_t all = meshTriangles(s);
  for (gl::Shading shading : {gl::Shading::PerPixel, gl::Shading::PerVertex}) {
    std::size_t never = 0, always = 0;
    const Image8 a = drawCpuCulled(r, s, 320, 240, gl::CpuCulling::Never, &never, shading);
    const Image8 b = drawCpuCulled(r, s, 320, 240, gl::CpuCulling::Always, &always, shading);
    EXPECT_EQ(never, all);
    EXPECT_LT(always, all / 2);  // back faces, off-screen parts, triangles between pixel centres
    EXPECT_EQ(differingPixels(a, b), 0u);
  }
  std::size_t n = 0;
  drawCpuCulled(r, s, 320, 240, gl::CpuCulling::Always, &n, gl::Shading::PerPixel, true);
  EXPECT_EQ(n, all) << "a wireframe's lines are not sampled at pixel centres: nothing dropped";
  drawCpuCulled(r, s, 320, 240, gl::CpuCulling::Auto, &n);
  if (r.softwareRasterizer())
    EXPECT_LT(n, all) << "Auto culls the large torus on a software rasteriser";
  else
    EXPECT_EQ(n, all);
}

TEST(GlCulling, CpuCullingWithTheEyeAmongTheTriangles) {
  headless().makeCurrent();
  Scene s;
  // The eye inside a tessellated sphere, a torus cut by the near plane and partly behind the
  // eye, a plane running under the eye to the far plane.
  s.objects.push_back(Object::meshObject(
      makeSphere(20.0f, 200), Material(glm::vec3(0.3f, 0.7f, 0.4f), 0.2f, 0.6f, 0.3f, 0.5f)));
  s.objects.push_back(Object::meshObject(makeTorus(3.0f, 1.0f, 200), Material()));
  s.objects.back().worldFromObject[3] = glm::vec4(3.5f, 3.5f, 3.5f, 1);
  Object floor =
      Object::meshObject(makePlane(200.0f, 150), Material(glm::vec3(0.8f), 0.1f, 0.7f, 0.2f, 0.3f));
  floor.worldFromObject[3] = glm::vec4(0, 0, -1.0f, 1);
  s.objects.push_back(floor);
  s.camera.near = 0.5f;
  s.camera.far = 60.0f;
  gl::Renderer r;
  r.setScene(s);
  std::size_t never = 0, always = 0;
  const Image8 a = drawCpuCulled(r, s, 200, 150, gl::CpuCulling::Never, &never);
  const Image8 b = drawCpuCulled(r, s, 200, 150, gl::CpuCulling::Always, &always);
  EXPECT_LT(always, never);
  EXPECT_EQ(differingPixels(a, b), 0u);
  EXPECT_GE(fractionWithin(b, to8bit(render(s, RenderOptions(200, 150))), 3), 0.99);
}

TEST(GlCulling, CpuCullingOfOneMeshDrawnTwiceInAFrame) {
  headless().makeCurrent();
  gl::Renderer r;
  const gl::Renderer::MeshHandle torus = r.uploadMesh(makeTorus(1.0f, 0.4f, 200));
  const Material m(glm::vec3(0.4f, 0.5f, 0.9f), 0.1f, 0.6f, 0.5f, 0.7f);
  const auto frame = [&](gl::CpuCulling c) {
    gl::Framebuffer fb(200, 150);
    fb.bind();
    gl::DrawOptions d;
    d.width = 200;
    d.height = 150;
    d.cpuCulling = c;
    r.beginFrame(Scene{}, d);
    glm::mat4 M(1.0f);
    for (float x : {-1.2f, 1.2f}) {  // the second draw re-sends the indices the first one used
      M[3] = glm::vec4(x, -x, 0.0f, 1.0f);
      r.drawMesh(torus, m, M);
    }
    r.endFrame();
    return to8bit(fb.read());
  };
  const Image8 a = frame(gl::CpuCulling::Never), b = frame(gl::CpuCulling::Always);
  EXPECT_LT(r.submittedTriangles(), 2 * 80000u);
  EXPECT_EQ(differingPixels(a, b), 0u);
  r.releaseMesh(torus);
}

TEST(GlParity, SpheresCutByTheFarPlane) {
  // The far plane cuts through the sphere: the CPU renderer keeps the hits nearer than it,
  // and so must the impostor, whose proxy's back faces lie beyond the far plane.
  Scene s;
  s.objects.push_back(Object::sphere(glm::vec3(0.0f), 1.0f, Material()));
  s.camera.far = 8.2f;  // the sphere spans 7.66 to 9.66 along the view axis
  expectGlMatchesCpu(s, 160, 120);
  s.camera.far = 100.0f;
  s.objects[0] = Object::sphere(glm::vec3(-50.0f, -50.0f, -50.0f), 3.0f, Material());  // at 95.3
  s.camera.fovy = 10.0f;
  expectGlMatchesCpu(s, 160, 120);
  // The eye inside the proxy but outside the sphere, and inside the sphere: the proxy's
  // back faces then also pass behind the eye (no near clipping with depth clamp).
  s.objects[0] = Object::sphere(glm::vec3(0.0f), 1.0f,
                                Material(glm::vec3(0.3f, 0.6f, 0.9f), 0.1f, 0.6f, 0.5f, 0.7f));
  s.camera.fovy = 60.0f;
  s.camera.near = 0.05f;
  s.camera.position = glm::vec3(0.75f, 0.7f, 0.6f);  // 1.19 from the centre
  expectGlMatchesCpu(s, 160, 120);
  s.camera.position = glm::vec3(0.3f, 0.2f, 0.25f);
  s.camera.target = glm::vec3(-1.0f, 0.3f, 0.0f);
  expectGlMatchesCpu(s, 160, 120);
}

TEST(GlParity, SphereProxyIsConvexAndContainsTheUnitSphere) {
  const Mesh m = gl::sphereProxy();
  EXPECT_TRUE(boundsSolid(m));
  int faces = 0;
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 a = m.positions[t.x], b = m.positions[t.y], c = m.positions[t.z];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) < 1e-6f) continue;
    ++faces;
    const glm::vec3 u = glm::normalize(n);
    const float d = glm::dot(u, a);
    EXPECT_GE(d, 1.0f) << "a face plane cuts the unit sphere";
    for (const glm::vec3& p : m.positions) ASSERT_LE(glm::dot(u, p), d + 1e-5f) << "not convex";
  }
  EXPECT_GT(faces, 100);
  // Tighter than the cube [-1,1]^3 (corners at 1.73): every corner within 5 % of the sphere.
  for (const glm::vec3& p : m.positions) EXPECT_LT(glm::length(p), 1.05f);
}

TEST(GlParity, OmissionsAreNamed) {
  Scene s;
  s.objects.push_back(Object::sphere(glm::vec3(0.0f), 1.0f, Material()));
  EXPECT_TRUE(gl::glOmissions(s).empty());
  s.objects[0].material.reflection = 0.5f;
  ASSERT_EQ(gl::glOmissions(s).size(), 1u);
  EXPECT_NE(gl::glOmissions(s)[0].find("mirrors"), std::string::npos);
  s.objects[0].material.reflection = 0.0f;
  s.objects[0].material.bump.kind = Texture::Kind::Waves;
  ASSERT_EQ(gl::glOmissions(s).size(), 1u);
  EXPECT_NE(gl::glOmissions(s)[0].find("bump"), std::string::npos);
  s.raytrace.shadows = true;
  EXPECT_EQ(gl::glOmissions(s).size(), 2u);
}
