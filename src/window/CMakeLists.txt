# illum::window: GLFW windows with an OpenGL 3.3 context and the program API (illum::run).
add_library(illum_window STATIC
  actions.cpp         # the one table of keys and mouse actions, and the help made from it
  context_glfw.cpp    # a GLFW window as an illum::gl::Context
  headless_run.cpp    # the one headless runner: N frames drawn offscreen, then the PNG
  loop.cpp            # the one window loop: events through the table, frames, swaps
  program.cpp)        # illum::run: a scene in a window, or headless
add_library(illum::window ALIAS illum_window)
illum_defaults(illum_window)
target_include_directories(illum_window PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(illum_window PUBLIC illum::gl illum::io PRIVATE glfw)
