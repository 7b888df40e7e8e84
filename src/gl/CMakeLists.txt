# illum::gl: the OpenGL 3.3 renderer (the shared formulas compiled as GLSL), headless contexts
# through EGL, and its CPU-side culling of large meshes.
set(glsl_sources
  ${PROJECT_SOURCE_DIR}/include/illum/shading/illumination.glsl
  shaders/lighting.glsl shaders/mesh_vert.glsl shaders/mesh_frag.glsl shaders/sphere_vert.glsl
  shaders/sphere_frag.glsl shaders/overlay_vert.glsl shaders/overlay_frag.glsl)
list(TRANSFORM glsl_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ REGEX "^shaders/")
set(embedded ${PROJECT_BINARY_DIR}/generated/gl/embedded_glsl.cpp)
set(embedded_header ${PROJECT_BINARY_DIR}/generated/gl/embedded_glsl.h)
string(REPLACE ";" "|" glsl_arg "${glsl_sources}")
add_custom_command(
  OUTPUT ${embedded} ${embedded_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} -DHEADER=${embedded_header}
          -DINPUTS=${glsl_arg} -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${glsl_sources} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding the GLSL sources" VERBATIM)
# In a WebAssembly build (EMSCRIPTEN, docs/web.md) the same renderer draws with WebGL2
# (OpenGL ES 3.0 headers, GLSL ES 3.00): no EGL contexts, no headless pictures, no TBB.
set(gl_sources
  frame_memory.cpp    # the allocator setting for big frames (the applications' choice)
  framebuffer.cpp     # offscreen framebuffers, read back or copied into a window
  gpu_mesh.cpp        # meshes in GPU buffers, drawn whole or CPU-culled range by range
  mesh_topology.cpp   # whether a mesh bounds a solid (exact back-face culling)
  programs.cpp        # the lit programs of each model and their uniform locations
  renderer.cpp        # the renderer: scenes, frames, draws, overlays
  screen_culling.cpp  # the CPU-side culling of meshes larger than the picture
  shader.cpp)         # shader programs assembled around illumination.glsl
if(NOT EMSCRIPTEN)
  list(APPEND gl_sources
    context_egl.cpp   # headless OpenGL through EGL (surfaceless Mesa or a GPU)
    headless.cpp)     # HeadlessRenderer (a context and a renderer as one object), renderGl
endif()
add_library(illum_gl STATIC ${gl_sources} ${embedded})
add_library(illum::gl ALIAS illum_gl)
illum_defaults(illum_gl)
target_include_directories(illum_gl PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
if(EMSCRIPTEN)
  target_link_libraries(illum_gl PUBLIC illum::core)
  target_link_options(illum_gl PUBLIC -sUSE_WEBGL2=1 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2)
else()
  target_link_libraries(illum_gl PUBLIC illum::core PkgConfig::EPOXY PRIVATE TBB::tbb)
endif()
