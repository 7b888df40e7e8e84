#pragma once
// Shader programs assembled from strings: `#version 330 core` (`#version 300 es` and precision
// lines in a WebAssembly build, for WebGL2), a prelude, the shared
// formulas (illumination.glsl), the GLSL lighting loop, then the stage's own code.

#include "illum/gl/gl_api.h"

#include <string>

namespace illum::gl {

/// The full source of a stage: version, prelude, shared formulas, lighting, `body`.
/// `defines` (e.g. "#define ILLUM_PER_VERTEX 1\n") go right after the version line.
std::string assembleStage(const char* body, bool withLighting, const char* defines = "");
/// The shared formulas, include/illum/shading/illumination.glsl, as compiled into the library.
const char* illuminationGlsl();
/// Compiles and links a program; throws GlError naming `name` with the driver's log.
GLuint buildProgram(const std::string& name, const std::string& vertex,
                    const std::string& fragment);

}  // namespace illum::gl
