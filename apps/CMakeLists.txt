# The `illum` command (render, figure, decompose, view) with its viewer (GLFW + Dear ImGui;
# ImGui stays out of the libraries).
find_package(CLI11 REQUIRED)
add_executable(illum
  illum/main.cpp      # options, signals, exit codes
  illum/commands.cpp  # the subcommands
  viewer/input.cpp    # the viewer's mouse, keys and probe
  viewer/panels.cpp   # the viewer's side panels (ImGui)
  viewer/viewer.cpp)  # the viewer's window and loop
illum_program(illum)
target_include_directories(illum PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(illum PRIVATE illum::cpu illum::gl illum::window illum::io CLI11::CLI11
                      PkgConfig::IMGUI glfw)
