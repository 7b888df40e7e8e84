cmake_minimum_required(VERSION 3.20)
project(illum VERSION 0.1.0 LANGUAGES C CXX)

# illum: the classic illumination models (ambient, Lambert, Phong) as a library,
# a CPU reference renderer (Embree) and the `illum` command line.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Everything is position-independent: the libg3x layer is a shared library (libg3x.so) that
# C programs link with `pkg-config --libs g3x`, and it contains the other libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ILLUM_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(ILLUM_BUILD_TESTS "Build the tests" ON)
option(ILLUM_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(ILLUM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Put the `illum` executable at build/illum, as the README says.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(glm REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# --- illum::core: model, camera, scene, meshes, images, scene files (no OpenGL) ---
# Every .cpp of src/core (model, camera, scene, meshes, images, scene files) and src/rt
# (the Embree renderer) is part of the library.
file(GLOB ILLUM_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/core/*.cpp ${CMAKE_SOURCE_DIR}/src/rt/*.cpp)
add_library(illum_core ${ILLUM_CORE_SOURCES})
add_library(illum::core ALIAS illum_core)
target_include_directories(illum_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(illum_core
  PUBLIC glm::glm
  PRIVATE embree TBB::tbb assimp::assimp PkgConfig::STB ZLIB::ZLIB Threads::Threads)
target_compile_definitions(illum_core PRIVATE
  ILLUM_FONT_DIR="/usr/share/fonts/truetype/dejavu")

# --- illum::gl: the OpenGL 3.3 renderer and its contexts (headless EGL; GLFW in the viewer) ---
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
file(GLOB ILLUM_GLSL CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/gl/shaders/*.glsl)
set(ILLUM_EMBEDDED_GLSL ${CMAKE_BINARY_DIR}/generated/embedded_glsl.cpp)
string(REPLACE ";" "|" ILLUM_GLSL_ARG "${CMAKE_SOURCE_DIR}/include/illum/shading/illumination.glsl;${ILLUM_GLSL}")
add_custom_command(
  OUTPUT ${ILLUM_EMBEDDED_GLSL}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ILLUM_EMBEDDED_GLSL}
          -DINPUTS=${ILLUM_GLSL_ARG} -P ${CMAKE_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/include/illum/shading/illumination.glsl ${ILLUM_GLSL}
          ${CMAKE_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding the GLSL sources" VERBATIM)
file(GLOB ILLUM_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/gl/*.cpp)
add_library(illum_gl ${ILLUM_GL_SOURCES} ${ILLUM_EMBEDDED_GLSL})
add_library(illum::gl ALIAS illum_gl)
target_include_directories(illum_gl PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(illum_gl PUBLIC illum::core PRIVATE PkgConfig::EPOXY TBB::tbb)

# --- illum::g3x: libg3x's API on illum (libg3x.so + g3x.pc), for the course's C programs ---
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
file(GLOB ILLUM_G3X_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/g3x/*.cpp)
add_library(illum_g3x SHARED ${ILLUM_G3X_SOURCES})
add_library(illum::g3x ALIAS illum_g3x)
set_target_properties(illum_g3x PROPERTIES OUTPUT_NAME g3x LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(illum_g3x PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include/g3x> $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_SOURCE_DIR}/src)
# Our own sources call the real glEnable/glDisable (g3x.h wraps them for programs).
target_compile_definitions(illum_g3x PRIVATE G3X_NO_GL_WRAPPERS)
# Export the g3x API only (cmake/g3x.map), not the illum libraries linked inside nor our own
# C++ internals.
target_link_options(illum_g3x PRIVATE -Wl,--exclude-libs,ALL
                    -Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/g3x.map)
set_target_properties(illum_g3x PROPERTIES LINK_DEPENDS ${CMAKE_SOURCE_DIR}/cmake/g3x.map)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
target_link_libraries(illum_g3x PUBLIC OpenGL::GL OpenGL::GLU m PRIVATE illum::gl PkgConfig::EPOXY PkgConfig::IMGUI glfw)
configure_file(${CMAKE_SOURCE_DIR}/cmake/g3x.pc.in ${CMAKE_BINARY_DIR}/g3x.pc @ONLY)

# --- installation (make install; cmake --install build --prefix DIR): the illum command,
# libg3x.so, its headers and a relocatable g3x.pc, so that `pkg-config g3x` works without
# PKG_CONFIG_PATH once the prefix is a standard one (/usr/local by default) ---
include(GNUInstallDirs)
configure_file(${CMAKE_SOURCE_DIR}/cmake/g3x-installed.pc.in ${CMAKE_BINARY_DIR}/installed/g3x.pc @ONLY)
install(TARGETS illum_g3x LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/g3x DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_BINARY_DIR}/installed/g3x.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# --- the command line, with the viewer (GLFW + Dear ImGui; ImGui stays out of the library) ---
target_link_libraries(illum_gl PRIVATE glfw)
file(GLOB ILLUM_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/viewer/*.cpp)
add_executable(illum apps/illum/main.cpp apps/illum/commands.cpp ${ILLUM_VIEWER_SOURCES})
target_include_directories(illum PRIVATE ${CMAKE_SOURCE_DIR}/apps)
target_link_libraries(illum PRIVATE illum::core illum::gl CLI11::CLI11 PkgConfig::IMGUI PkgConfig::EPOXY glfw)
install(TARGETS illum RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

option(ILLUM_BUILD_EXAMPLES "Build the examples" ON)
if(ILLUM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(ILLUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ILLUM_BUILD_BENCH)
  find_package(benchmark QUIET)
  add_subdirectory(bench)  # the benchmark binary itself needs Google Benchmark
endif()
