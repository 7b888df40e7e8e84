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

struct Course {
  GLuint program = 0;
  GLint color = -1, ambi = -1, diff = -1, spec = -1, shine = -1, lit = -1;
  bool bound = false;
} gCourse;

std::string stage(const char* body) {
  std::string s = "#version 330 compatibility\n#define ILLUM_FN\n#line 1 1\n";
  s += illum::gl::illuminationGlsl();
  s += "\n#line 1 3\n";
  s += body;
  return s;
}

}  // namespace

void courseBegin() {
  if (!gCourse.program) {
    gCourse.program = illum::gl::buildProgram("g3x course model", stage(kVertex), stage(kFragment));
    auto u = [](const char* n) { return glGetUniformLocation(gCourse.program, n); };
    gCourse.color = u("uColor");
    gCourse.ambi = u("uAmbi");
    gCourse.diff = u("uDiff");
    gCourse.spec = u("uSpec");
    gCourse.shine = u("uShine");
    gCourse.lit = u("uLit");
  }
  glUseProgram(gCourse.program);
  gCourse.bound = true;
  // libg3x's initial material is white (its light colours), shininess 0.
  courseMaterial(G3Xcolor{1, 1, 1, 0}, 1.0f, 1.0f, 1.0f, 0.0f);
  courseLighting(true);
}

void courseEnd() {
  glUseProgram(0);
  gCourse.bound = false;
}

void courseMaterial(const G3Xcolor& col, float ambi, float diff, float spec, float shine) {
  if (!gCourse.bound) return;
  glUniform3f(gCourse.color, col.r, col.g, col.b);
  glUniform1f(gCourse.ambi, ambi);
  glUniform1f(gCourse.diff, diff);
  glUniform1f(gCourse.spec, spec);
  glUniform1f(gCourse.shine, shine);
}

void courseLighting(bool on) {
  state().lighting = on;
  if (gCourse.bound) glUniform1i(gCourse.lit, on ? 1 : 0);
}

}  // namespace illum::g3x
