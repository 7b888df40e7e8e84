cmake_minimum_required(VERSION 3.20)
project(illum VERSION 0.1.0 LANGUAGES C CXX)

# illum: the classic illumination models (ambient, Lambert, Phong) as a library in layers
# (docs/architecture.md), each a target that uses only those below it:
#
#   core    the model, scenes and scene files, camera, primitives, overlays (GLM only)
#   io      mesh files (assimp), images and PNG, outputs written atomically, fonts
#   cpu     the CPU renderer and ray tracer (Embree, TBB)
#   gl      the OpenGL 3.3 renderer and headless contexts (libepoxy, EGL)
#   window  GLFW windows, the one table of keys and mouse actions, the program API
#   g3x     libg3x's C API on illum (libg3x.so)
#   apps    the `illum` command and its viewer

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Everything is position-independent: the libg3x layer is a shared library (libg3x.so) that
# C programs link with `pkg-config --libs g3x`, and it contains the other libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The optional layers, each on by default; with all of them off only the portable core is
# built (tests/portable checks that it then needs nothing but GLM).
option(ILLUM_WITH_TBB "Parallel loops of the core on TBB (a plain loop without)" ON)
option(ILLUM_WITH_IO "The io layer: mesh files (assimp), images, PNG" ON)
option(ILLUM_WITH_EMBREE "The CPU renderer (Embree 3, TBB); needs io" ON)
option(ILLUM_WITH_GL "The OpenGL renderer (libepoxy, EGL; WebGL2 under emscripten)" ON)
option(ILLUM_WITH_GLFW "Windows, the viewer and libg3x (GLFW, Dear ImGui); needs gl and io" ON)
option(ILLUM_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(ILLUM_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(ILLUM_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(ILLUM_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
set(ILLUM_FONT_DIR "/usr/share/fonts/truetype/dejavu" CACHE PATH
    "Where the figures' labels find DejaVuSans.ttf")

if(ILLUM_WITH_EMBREE AND NOT ILLUM_WITH_IO)
  message(FATAL_ERROR "ILLUM_WITH_EMBREE needs ILLUM_WITH_IO")
endif()
if(ILLUM_WITH_EMBREE AND NOT ILLUM_WITH_TBB)  # its tiles run on the core's parallelFor
  message(FATAL_ERROR "ILLUM_WITH_EMBREE needs ILLUM_WITH_TBB")
endif()
if(ILLUM_WITH_GLFW AND NOT (ILLUM_WITH_GL AND ILLUM_WITH_IO))
  message(FATAL_ERROR "ILLUM_WITH_GLFW needs ILLUM_WITH_GL and ILLUM_WITH_IO")
endif()

# illum_defaults(target): the project's warnings and, with ILLUM_SANITIZE, the sanitizers, for
# one of our own targets (not for a parent project's).
add_library(illum_defaults INTERFACE)
target_compile_options(illum_defaults INTERFACE -Wall -Wextra)
if(ILLUM_SANITIZE)
  target_compile_options(illum_defaults INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(illum_defaults INTERFACE -fsanitize=address,undefined)
endif()
function(illum_defaults target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:illum_defaults>)
endfunction()
# illum_program(target): a program of ours, put at the top of the build folder (build/illum,
# build/examples/..., the benchmark tools) where the README and the scripts find it.
function(illum_program target)
  illum_defaults(${target})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

if(EMSCRIPTEN)
  # WebAssembly (the portable core, and the gl layer on WebGL2: docs/web.md): Debian's GLM
  # headers live in /usr/include, which must not be on emscripten's include path (the host's C
  # library headers would win there), so the core sees an include folder holding only a link
  # to GLM.
  set(ILLUM_GLM_DIR "/usr/include/glm" CACHE PATH "GLM's headers, for WebAssembly builds")
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/glm-include)
  file(CREATE_LINK ${ILLUM_GLM_DIR} ${PROJECT_BINARY_DIR}/glm-include/glm SYMBOLIC)
  add_library(glm::glm INTERFACE IMPORTED)
  target_include_directories(glm::glm INTERFACE ${PROJECT_BINARY_DIR}/glm-include)
else()
  find_package(glm REQUIRED)
endif()
find_package(Threads REQUIRED)
if(ILLUM_WITH_TBB OR ILLUM_WITH_EMBREE OR (ILLUM_WITH_GL AND NOT EMSCRIPTEN))
  find_package(TBB REQUIRED)
endif()
if(ILLUM_WITH_IO OR (ILLUM_WITH_GL AND NOT EMSCRIPTEN) OR ILLUM_WITH_GLFW)
  find_package(PkgConfig REQUIRED)
endif()
# Each layer's libraries, found here so that every folder sees their targets.
if(ILLUM_WITH_IO)
  find_package(assimp REQUIRED)
  find_package(ZLIB REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()
if(ILLUM_WITH_EMBREE)
  find_package(embree 3 REQUIRED)
endif()
if(ILLUM_WITH_GL AND NOT EMSCRIPTEN)  # WebGL2 needs no loader (src/gl/CMakeLists.txt)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
endif()
if(ILLUM_WITH_GLFW)
  find_package(glfw3 3.3 REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()

add_subdirectory(src/core)
if(ILLUM_WITH_IO)
  add_subdirectory(src/io)
endif()
if(ILLUM_WITH_EMBREE)
  add_subdirectory(src/cpu)
endif()
if(ILLUM_WITH_GL)
  add_subdirectory(src/gl)
endif()
if(ILLUM_WITH_GLFW)
  add_subdirectory(src/window)
  add_subdirectory(src/g3x)
endif()
add_subdirectory(python)  # the Python module, with ILLUM_WITH_PYTHON (python/CMakeLists.txt)

set(ILLUM_FULL OFF)
if(ILLUM_WITH_IO AND ILLUM_WITH_EMBREE AND ILLUM_WITH_GL AND ILLUM_WITH_GLFW)
  set(ILLUM_FULL ON)
endif()
if(ILLUM_FULL)
  add_subdirectory(apps)
  # --- installation (make install; cmake --install build --prefix DIR): the illum command,
  # libg3x.so, its headers and a relocatable g3x.pc, so that `pkg-config g3x` works without
  # PKG_CONFIG_PATH once the prefix is a standard one (/usr/local by default) ---
  include(GNUInstallDirs)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/g3x-installed.pc.in ${PROJECT_BINARY_DIR}/installed/g3x.pc @ONLY)
  install(TARGETS illum RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(TARGETS illum_g3x LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/g3x DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES ${PROJECT_BINARY_DIR}/installed/g3x.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  if(ILLUM_BUILD_EXAMPLES)
    add_subdirectory(examples)
  endif()
  if(ILLUM_BUILD_BENCH)
    find_package(benchmark QUIET)
    add_subdirectory(bench)  # the benchmark binary itself needs Google Benchmark
  endif()
endif()

if(ILLUM_BUILD_TESTS)
  enable_testing()
  if(ILLUM_FULL)
    add_subdirectory(tests)
  else()
    message(STATUS "illum: tests need every layer; they are off in this configuration")
  endif()
endif()
