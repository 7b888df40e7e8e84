// G3X_MODEL=course: the same legacy drawing (glBegin/glVertex, glut shapes, the matrix
// stack) shaded per pixel with the course model, from the light and material state the
// program set. The shader reads OpenGL's compatibility built-ins (gl_Vertex, gl_Normal,
// gl_ModelViewMatrix, gl_LightSource) and evaluates the shared formulas of
// include/illum/shading/illumination.glsl in eye space (the eye at the origin).

#include <epoxy/gl.h>

#include <string>

#include "illum/gl/shader.h"
#include "state.h"

namespace illum::g3x {
namespace {

const char* kVertex = R"(
out vec3 vPosition;
out vec3 vNormal;
out vec4 vColor;
void main() {
  vPosition = (gl_ModelViewMatrix * gl_Vertex).xyz;
  vNormal = gl_NormalMatrix * gl_Normal;
  vColor = gl_Color;
  gl_Position = ftransform();
}
)";

const char* kFragment = R"(
in vec3 vPosition;
in vec3 vNormal;
in vec4 vColor;
uniform vec3 uColor;
uniform float uAmbi;
uniform float uDiff;
uniform float uSpec;
uniform float uShine;
uniform int uLit;  // 0 while the program has switched GL_LIGHTING off (lines, overlays)
out vec4 fragColor;
void main() {
  if (uLit == 0) {
    fragColor = vColor;
    return;
  }
  vec3 N = normalize(vNormal);
  vec3 v = normalize(-vPosition);
  if (dot(N, v) < 0.0) N = -N;  // the side facing the viewer is lit (model.md §7)
  vec4 L = gl_LightSource[0].position;  // eye space, positional (libg3x: w = 1)
  vec3 w = normalize(L.xyz - vPosition * L.w);
  vec3 c = illum_ambient(ILLUM_MODEL_COURSE, uColor, uAmbi, vec3(1.0));
  c += illum_light_contribution(ILLUM_MODEL_COURSE, ILLUM_ALL_COMPONENTS, N, w, v, uColor, uAmbi,
                                uDiff, uSpec, uShine, gl_LightSource[0].ambient.rgb,
                                gl_LightSource[0].diffuse.rgb, gl_LightSource[0].specular.rgb);
  fragColor = vec4(illum_clamp_color(c), 1.0);
}
)";

std::string stage(const char* body) {
  std::string s = "#version 330 compatibility\n#define ILLUM_FN\n#line 1 1\n";
  s += illum::gl::illuminationGlsl();
  s += "\n#line 1 3\n";
  s += body;
  return s;
}

}  // namespace

void courseBegin() {
  CourseProgram& c = state().course;
  if (!c.program) {
    c.program = illum::gl::buildProgram("g3x course model", stage(kVertex), stage(kFragment));
    auto u = [&](const char* n) { return glGetUniformLocation(c.program, n); };
    c.color = u("uColor");
    c.ambi = u("uAmbi");
    c.diff = u("uDiff");
    c.spec = u("uSpec");
    c.shine = u("uShine");
    c.lit = u("uLit");
  }
  glUseProgram(c.program);
  c.bound = true;
  // libg3x's initial material is white (its light colours), shininess 0.
  courseMaterial(G3Xcolor{1, 1, 1, 0}, 1.0f, 1.0f, 1.0f, 0.0f);
  courseLighting(true);
}

void courseEnd() {
  glUseProgram(0);
  state().course.bound = false;
}

void courseMaterial(const G3Xcolor& col, float ambi, float diff, float spec, float shine) {
  const CourseProgram& c = state().course;
  if (!c.bound) return;
  glUniform3f(c.color, col.r, col.g, col.b);
  glUniform1f(c.ambi, ambi);
  glUniform1f(c.diff, diff);
  glUniform1f(c.spec, spec);
  glUniform1f(c.shine, shine);
}

void courseLighting(bool on) {
  G3xState& s = state();
  s.lighting = on;
  if (s.course.bound) glUniform1i(s.course.lit, on ? 1 : 0);
}

}  // namespace illum::g3x
