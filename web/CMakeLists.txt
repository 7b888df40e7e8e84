# The web page (docs/web.md): illum's portable core and its OpenGL renderer on WebGL2, compiled
# to WebAssembly with emscripten, and the static site around them. Configure with emcmake
# (`make web` does: build-web/site/ is the site).
cmake_minimum_required(VERSION 3.20)
project(illum_web LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/ builds with emscripten: emcmake cmake -S web -B build-web")
endif()
# The portable core and the gl layer only (no io, CPU renderer, windows: docs/web.md).
set(ILLUM_WITH_TBB OFF CACHE BOOL "")
set(ILLUM_WITH_IO OFF CACHE BOOL "")
set(ILLUM_WITH_EMBREE OFF CACHE BOOL "")
set(ILLUM_WITH_GL ON CACHE BOOL "")
set(ILLUM_WITH_GLFW OFF CACHE BOOL "")
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. illum)

set(site ${PROJECT_BINARY_DIR}/site)
add_executable(illum_web
  src/page.cpp         # the page's entry points: start, load a scene, draw, the controls
  src/page_state.cpp   # what the page holds: camera coordinates, probe, the state as JSON
  src/page_input.cpp   # keys, mouse and touch through the viewer's rows of the one table
  src/page_raytrace.cpp  # the ray-traced view: the CPU renderer's tracer on the portable BVH
  src/present.cpp      # the frame onto the canvas: a float target, rounded as to8bit on the GPU
  src/assets.cpp       # the files a scene names, from the module's file system
  src/obj_reader.cpp   # OBJ meshes as the desktop's assimp reads them
  src/stb_image.cpp    # stb_image's implementation (the desktop links libstb)
  ../src/io/image_read.cpp   # image files, read as the desktop reads them
  ../src/io/input_file.cpp   # regular files only, as on the desktop
  ../src/window/actions.cpp)  # that table (illum/window/actions.h: GLFW's key codes only)
target_link_libraries(illum_web PRIVATE illum::gl)
# stb_image from Debian's libstb-dev: its folder searched last, after emscripten's own headers.
target_compile_options(illum_web PRIVATE -idirafter /usr/include/stb)
set_source_files_properties(src/stb_image.cpp PROPERTIES COMPILE_OPTIONS -w)
# The page reads the scene format's ranges and the shortest-decimal messages of the core
# (src/core/scene_values.h, decimal.h) for its controls' values.
target_include_directories(illum_web PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_compile_options(illum_web PRIVATE -Wall -Wextra)
target_link_options(illum_web PRIVATE
  # SINGLE_FILE: the wasm inside illum.js, so that a page opened from disk can load it.
  -sENVIRONMENT=web -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=0 -sSINGLE_FILE=1
  "-sEXPORTED_FUNCTIONS=_illum_start,_illum_load,_illum_set_view,_illum_set_decompose,\
_illum_draw,_illum_draw_traced,_illum_error,_illum_state,_illum_set_material,_illum_set_light,_illum_set_camera,\
_illum_set_background,_illum_select,_illum_probe,_illum_key,_illum_char,_illum_pointer,\
_illum_wheel,_illum_tick,_illum_help,_illum_falloff,_illum_finish,_illum_set_present,\
_illum_asset_paths,_malloc,_free"
  # FS: site/illum-assets.js writes the scene's files into the module's file system.
  -sFORCE_FILESYSTEM=1 "-sEXPORTED_RUNTIME_METHODS=ccall,cwrap,FS")
set_target_properties(illum_web PROPERTIES OUTPUT_NAME illum RUNTIME_OUTPUT_DIRECTORY ${site})

# The static files and the example scenes, copied at each build.
add_custom_target(illum_site ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${site}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/site/index.html
          ${CMAKE_CURRENT_SOURCE_DIR}/site/illum-page.js
          ${CMAKE_CURRENT_SOURCE_DIR}/site/illum-page.css
          ${CMAKE_CURRENT_SOURCE_DIR}/site/illum-fetch.js
          ${CMAKE_CURRENT_SOURCE_DIR}/site/illum-assets.js ${site}
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/../scenes ${site}/scenes
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/embed_examples.py
          ${CMAKE_CURRENT_SOURCE_DIR}/../scenes ${site}/examples.js
  COMMENT "Copying the site's pages and the example scenes" VERBATIM)
add_dependencies(illum_site illum_web)
