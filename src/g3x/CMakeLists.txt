# illum::g3x: libg3x's C API on illum (libg3x.so + g3x.pc), for the course's C programs.
add_library(illum_g3x SHARED
  camlight.cpp        # g3x_SetCameraSpheric & co.: the camera and the light
  colors.cpp          # g3x_Color4fv, the colour maps
  control.cpp         # scrollbars, switches, buttons, popups
  controls_strip.cpp  # the controls as ImGui widgets in a strip beside the drawing area
  course.cpp          # G3X_MODEL=course: the course model per pixel on legacy drawing
  draw.cpp            # g3x_Repere and the other drawing helpers
  frame.cpp           # libg3x's GL state and frame (MainStart, g3x_DrawDisplay)
  geom.cpp            # points, vectors and their operations
  glut.cpp            # the GLUT subset libg3x programs call
  glut_shapes.cpp     # glutSolidSphere & co.
  headless.cpp        # G3X_SNAPSHOT / G3X_FRAMES: a run on the window layer's headless runner
  help.cpp            # the ? key: libg3x's info panel and its text
  material.cpp        # g3x_Material: libg3x's glMaterial mapping
  pnm.cpp             # g3x_PnmRead/Write, g3x_ImageRead
  quaternions.cpp     # quaternions
  snapshot.cpp        # snapshots of the drawing area: Ctrl+p/j, g3x_AutoSnap_*, g3x_Snapshot
  state.cpp           # the one G3xState and its accessor, defaults, the exit function
  teapot.cpp          # the Utah teapot
  text.cpp            # g3x_Write and bitmap text
  tools.cpp           # g3x_Chrono, random numbers...
  transfo.cpp         # g3x_Transfo: 4x4 transforms
  window.cpp          # g3x_InitWindow, g3x_MainStart, g3x_Quit...: the window API
  window_loop.cpp)    # a program in a window, on the window layer's loop and key table
add_library(illum::g3x ALIAS illum_g3x)
illum_defaults(illum_g3x)
set_target_properties(illum_g3x PROPERTIES OUTPUT_NAME g3x LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(illum_g3x
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/g3x> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
# Our own sources call the real glEnable/glDisable (g3x.h wraps them for programs).
target_compile_definitions(illum_g3x PRIVATE G3X_NO_GL_WRAPPERS)
# Export the g3x API only (cmake/g3x.map), not the illum libraries linked inside nor our own
# C++ internals.
target_link_options(illum_g3x PRIVATE -Wl,--exclude-libs,ALL
                    -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/g3x.map)
set_target_properties(illum_g3x PROPERTIES LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/g3x.map)
target_link_libraries(illum_g3x PUBLIC OpenGL::GL OpenGL::GLU m
                      PRIVATE illum::window illum::io PkgConfig::IMGUI glfw)
configure_file(${PROJECT_SOURCE_DIR}/cmake/g3x.pc.in ${PROJECT_BINARY_DIR}/g3x.pc @ONLY)
