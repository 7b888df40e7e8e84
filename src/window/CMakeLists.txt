# illum::window: GLFW windows with an OpenGL 3.3 context and the program API (illum::run).
add_library(illum_window STATIC
  context_glfw.cpp    # a GLFW window as an illum::gl::Context
  program.cpp)        # illum::run: a scene in a window, or headless
add_library(illum::window ALIAS illum_window)
illum_defaults(illum_window)
target_include_directories(illum_window PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(illum_window PUBLIC illum::gl illum::io PRIVATE glfw)
