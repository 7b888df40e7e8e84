#include "illum/gl/shader.h"

#include <sstream>
#include <vector>

#include "gl/embedded_glsl.h"
#include "illum/gl/context.h"

namespace illum::gl {
namespace {

#if defined(__EMSCRIPTEN__)
// WebGL2 compiles GLSL ES 3.00, which needs default precisions in the fragment stage; the
// shaders are otherwise the same text (docs/web.md), but for ILLUM_NO_DEPTH_CLAMP: OpenGL ES
// has no GL_DEPTH_CLAMP, which the sphere impostors' proxies need (sphere_vert.glsl).
constexpr const char* kVersion =
    "#version 300 es\nprecision highp float;\nprecision highp int;\n"
    "#define ILLUM_NO_DEPTH_CLAMP 1\n";
#else
constexpr const char* kVersion = "#version 330 core\n";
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
