#include "illum/gl/shader.h"

#include <sstream>
#include <vector>

#include "gl/embedded_glsl.h"
#include "illum/gl/context.h"

namespace illum::gl {
namespace {

#if defined(__EMSCRIPTEN__)
// WebGL2 compiles GLSL ES 3.00, which needs default precisions in the fragment stage; the
// shaders are otherwise the same text (docs/web.md), but for ILLUM_NO_DEPTH_CLAMP (OpenGL ES
// has no GL_DEPTH_CLAMP, which the sphere impostors' proxies need: sphere_vert.glsl) and
// ILLUM_OUTPUT: the page draws into the canvas's 8-bit buffer, whose store rounds exact
// halves its own way, so each colour is first rounded as to8bit does (docs/model.md §7,
// src/core/image.cpp toByte: clamp, the nearest k/255, halves away from zero; x − floor(x)
// is exact in floats), and k/255 is stored as k by any rounding. Harmless in a float target.
constexpr const char* kVersion =
    "#version 300 es\nprecision highp float;\nprecision highp int;\n"
    "#define ILLUM_NO_DEPTH_CLAMP 1\n"
    "float illum_to_byte(float v) {\n"
    "  if (!(v > 0.0)) return 0.0;\n"
    "  if (v >= 1.0) return 1.0;\n"
    "  float x = v * 255.0, f = floor(x);\n"
    "  return (x - f >= 0.5 ? f + 1.0 : f) / 255.0;\n"
    "}\n"
    "#define ILLUM_OUTPUT(c) vec4(illum_to_byte((c).r), illum_to_byte((c).g), "
    "illum_to_byte((c).b), (c).a)\n";
#else
// The framebuffers are float ones: colours are stored as computed (to8bit rounds on the CPU).
constexpr const char* kVersion = "#version 330 core\n#define ILLUM_OUTPUT(c) (c)\n";
#endif

}  // namespace

const char* illuminationGlsl() { return embedded::illumination; }

std::string assembleStage(const char* body, bool withLighting, const char* defines) {
  std::string s = kVersion;
  s += "#define ILLUM_FN\n";
  s += defines;
  // #line resets keep driver messages pointing into the right file (source string numbers:
  // 1 = illumination.glsl, 2 = lighting.glsl, 3 = the stage).
  s += "#line 1 1\n";
  s += embedded::illumination;
  if (withLighting) {
    s += "\n#line 1 2\n";
    s += embedded::lighting;
  }
  s += "\n#line 1 3\n";
  s += body;
  return s;
}

namespace {

// The driver's log on one line: its first message, and how many more lines follow.
std::string oneLine(const std::string& log) {
  std::istringstream in(log);
  std::string first, line;
  int more = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (first.empty())
      first = line;
    else
      ++more;
  }
  if (more > 0) first += " (+" + std::to_string(more) + " more lines)";
  return first;
}

// The info log of a shader or a program (getiv/getLog: glGetShaderiv/glGetShaderInfoLog or
// the program versions), on one line.
template <class GetIv, class GetLog>
std::string infoLog(GLuint object, GetIv getiv, GetLog getLog) {
  GLint len = 0;
  getiv(object, GL_INFO_LOG_LENGTH, &len);
  std::vector<char> log(static_cast<std::size_t>(len > 1 ? len : 1), '\0');
  getLog(object, len, nullptr, log.data());
  return oneLine(log.data());
}

GLuint compile(const std::string& name, GLenum type, const std::string& src) {
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(s, glGetShaderiv, glGetShaderInfoLog);
    glDeleteShader(s);
    throw GlError("shader \"" + name + "\" (" + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                  ") does not compile: " + log);
  }
  return s;
}

}  // namespace

GLuint buildProgram(const std::string& name, const std::string& vertex,
                    const std::string& fragment) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex);
  GLuint fs = 0;
  try {
    fs = compile(name, GL_FRAGMENT_SHADER, fragment);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(p, glGetProgramiv, glGetProgramInfoLog);
    glDeleteProgram(p);
    throw GlError("shader \"" + name + "\" does not link: " + log);
  }
  return p;
}

}  // namespace illum::gl
