#pragma once
// The OpenGL API the gl layer is written against: OpenGL 3.3 core through libepoxy natively,
// OpenGL ES 3.0 (WebGL2) through emscripten's headers in a WebAssembly build (docs/web.md).

#if defined(__EMSCRIPTEN__)
#include <GLES3/gl3.h>
#else
#include <epoxy/gl.h>
#endif
