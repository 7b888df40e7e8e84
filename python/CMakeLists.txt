# The `illum` Python module (docs/python.md): pybind11 bindings over the C++ library, no second
# implementation. The compiled part is `illum._illum`; the package python/illum/ re-exports it
# with the scene's parts (Material, Light, Camera, shapes, overlays) and its type stubs.
#
#   build/python/illum/     the package, importable with PYTHONPATH=build/python
#   make install            puts it under Debian's Python path (COMPONENT python)
#
# ILLUM_WITH_PYTHON is ON when pybind11 (Debian's python3-pybind11) and Python's headers are
# found and the CPU renderer is built; the OpenGL renderer is used when it is built too.

# Debian's packages (python3-numpy, python3-pytest, python3-pybind11, ...) install for Debian's
# interpreter; another python3 earlier in PATH (pyenv, a virtual environment) is not theirs.
# -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
# Off by default under the sanitizers: the module would need their runtime preloaded into Python.
set(illum_python_default OFF)
if(ILLUM_WITH_EMBREE AND NOT EMSCRIPTEN AND NOT ILLUM_SANITIZE)
  find_package(Python3 3.10 QUIET COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)  # Debian: /usr/lib/cmake/pybind11 (pybind11-dev)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(illum_python_default ON)
  endif()
endif()
option(ILLUM_WITH_PYTHON "The Python module (pybind11; needs the CPU renderer)" ${illum_python_default})
if(NOT ILLUM_WITH_PYTHON)
  if(ILLUM_WITH_EMBREE AND NOT EMSCRIPTEN AND NOT ILLUM_SANITIZE)
    message(STATUS "illum: no Python module (needs python3-pybind11 and python3-dev)")
  endif()
  return()
endif()
if(NOT ILLUM_WITH_EMBREE)
  message(FATAL_ERROR "ILLUM_WITH_PYTHON needs ILLUM_WITH_EMBREE (the CPU renderer)")
endif()
if(NOT pybind11_FOUND)
  find_package(Python3 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()

# The package in the build tree: build/python/illum/ holds the compiled module and a copy of
# python/illum/*.py{,i} (copied again whenever one changes).
set(ILLUM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "PYTHONPATH of the build tree")
set(package_files __init__.py __init__.pyi _parts.py _image.py _document.py py.typed)
set(copied)
foreach(f ${package_files})
  add_custom_command(
    OUTPUT ${ILLUM_PYTHON_DIR}/illum/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/illum/${f}
            ${ILLUM_PYTHON_DIR}/illum/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/illum/${f} VERBATIM)
  list(APPEND copied ${ILLUM_PYTHON_DIR}/illum/${f})
endforeach()
add_custom_target(illum_python_files DEPENDS ${copied})

# NO_EXTRAS: no LTO (the libraries are not built with it) and no strip step of its own.
pybind11_add_module(_illum MODULE NO_EXTRAS
  src/module.cpp   # the module: its functions and classes, registered by the files below
  src/errors.cpp   # illum's errors as Python exceptions (InputError is a ValueError)
  src/scene.cpp    # scenes from JSON text or a file, through the core's reader
  src/render.cpp   # render(): the renderers without the GIL, Ctrl-C, arrays without a copy
  src/probe.cpp    # probe(): the terms of the model at a pixel (the viewer's probe)
  src/figures.cpp  # figure(), decompose(), and PNG bytes for Jupyter
  )
illum_defaults(_illum)
target_link_libraries(_illum PRIVATE illum::cpu illum::io)
if(ILLUM_WITH_GL)
  target_link_libraries(_illum PRIVATE illum::gl)
  target_compile_definitions(_illum PRIVATE ILLUM_PYTHON_GL=1)
endif()
target_compile_definitions(_illum PRIVATE ILLUM_VERSION="${PROJECT_VERSION}")
set_target_properties(_illum PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ILLUM_PYTHON_DIR}/illum)
# The library's own functions stay inside the module: hidden (--exclude-libs), they are called
# directly rather than through the PLT as a shared object's exported functions are, and the
# module exports PyInit__illum alone (docs/performance.md, "The Python module").
target_link_options(_illum PRIVATE -Wl,--exclude-libs,ALL)
add_dependencies(_illum illum_python_files)

# The module's overhead benchmark (bench/python/run.sh): build/render_timer makes the same
# picture in C++ and through Python in one process, with an embedded interpreter.
if(ILLUM_BUILD_BENCH)
  find_package(Python3 QUIET COMPONENTS Development.Embed)
  if(Python3_Development.Embed_FOUND)
    add_executable(render_timer ${PROJECT_SOURCE_DIR}/bench/python/render_timer.cpp)
    target_link_libraries(render_timer PRIVATE illum::cpu illum::io pybind11::embed Python3::Python)
    illum_program(render_timer)
  endif()
endif()

# --- installation: the package under the Python path Debian uses. /usr/lib/python3/dist-packages
# for the prefix /usr (the .deb; Debian's python3 reads it for every 3.x), and
# lib/python3.X/dist-packages under any other prefix (/usr/local: Debian's python3 reads
# /usr/local/lib/python3.X/dist-packages). The prefix is the one given at install time
# (`cmake --install build --prefix DIR`, `make install PREFIX=...`, CPack), so the folder is
# chosen then; -DILLUM_PYTHON_INSTALL_DIR=lib/... (relative to the prefix) fixes it instead.
set(ILLUM_PYTHON_INSTALL_DIR "" CACHE STRING
    "Where `make install` puts the illum package, relative to the prefix (default: Debian's)")
set(local_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
set(files)
foreach(f ${package_files})
  list(APPEND files ${CMAKE_CURRENT_SOURCE_DIR}/illum/${f})
endforeach()
install(CODE "
  set(dir \"${ILLUM_PYTHON_INSTALL_DIR}\")
  if(dir STREQUAL \"\")
    if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
      set(dir lib/python3/dist-packages)
    else()
      set(dir ${local_dir})
    endif()
  endif()
  file(INSTALL \"$<TARGET_FILE:_illum>\" ${files}
       DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${dir}/illum\"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
" COMPONENT python)
