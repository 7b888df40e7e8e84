# The tests, beside the layer each one tests (tests/core, tests/io, tests/cpu, tests/gl,
# tests/g3x; tests/cli for the `illum` command; tests/portable for the core alone; tests/web
# for the web page), each registered here by name:
#   illum_tests     GoogleTest, no OpenGL context (core, io, cpu, and gl's CPU-side parts)
#   illum_gl_tests  GoogleTest, with an OpenGL context (headless through EGL)
#   illum_window_tests  GoogleTest, the window layer without a display (key table, docs)
#   g3x_tests       GoogleTest, linking libg3x.so only
#   cli.<script>    each tests/cli/<script>.sh, run with the illum executable, the source tree
#                   and a scratch folder
# A test that cannot run here (a tool missing) exits 77 and CTest reports it as skipped.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(illum_tests
  core/bvh_scene_test.cpp core/camera_test.cpp core/decimal_test.cpp core/image_test.cpp core/interaction_test.cpp core/json_value_test.cpp core/log_test.cpp
  core/numeric_range_test.cpp core/picker_test.cpp core/scene_file_test.cpp core/shading_test.cpp
  io/mesh_file_test.cpp io/output_file_test.cpp io/texture_read_test.cpp
  cpu/figures_test.cpp cpu/overlay_clip_test.cpp cpu/picker_parity_test.cpp
  cpu/portable_tracer_test.cpp cpu/raytrace_test.cpp cpu/reference_test.cpp
  cpu/render_test.cpp cpu/robust_render_test.cpp cpu/texture_test.cpp
  gl/mesh_topology_test.cpp gl/screen_culling_test.cpp)
add_executable(illum_gl_tests gl/frame_memory_test.cpp gl/gl_parity_test.cpp)
add_executable(g3x_tests
  g3x/g3x_control_test.cpp g3x/g3x_math_test.cpp g3x/g3x_pnm_read_test.cpp g3x/g3x_pnm_test.cpp
  g3x/glut_shapes_test.cpp)

foreach(binary illum_tests illum_gl_tests)
  target_link_libraries(${binary} PRIVATE illum::cpu illum::gl illum::io GTest::gtest GTest::gtest_main)
  target_include_directories(${binary} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${binary} PRIVATE
    ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ILLUM_TEST_TMP="${PROJECT_BINARY_DIR}/test-tmp")
  illum_defaults(${binary})
endforeach()
# The window layer's key table, its help and docs, and the headless frame count (no display).
add_executable(illum_window_tests window/actions_test.cpp)
target_link_libraries(illum_window_tests PRIVATE illum::window glfw GTest::gtest GTest::gtest_main)
target_compile_definitions(illum_window_tests PRIVATE ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
illum_defaults(illum_window_tests)
gtest_discover_tests(illum_window_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
# The libg3x layer's own tests link libg3x.so only (it contains the other libraries).
target_link_libraries(g3x_tests PRIVATE illum::g3x GTest::gtest GTest::gtest_main)
illum_defaults(g3x_tests)

# Mesa's llvmpipe keeps a few allocations of its JIT threads for the life of the process; under
# the sanitizers, leak checking is off for the processes that create a GL context (memory
# errors are still checked there), and on for everything else.
set(ILLUM_GL_TEST_PROPERTIES TIMEOUT 300)
if(ILLUM_SANITIZE)
  list(APPEND ILLUM_GL_TEST_PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
# A GoogleTest test that calls GTEST_SKIP (a package missing here) is reported as skipped.
set(ILLUM_GTEST_SKIP SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
gtest_discover_tests(illum_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ${ILLUM_GTEST_SKIP})
gtest_discover_tests(g3x_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ${ILLUM_GTEST_SKIP})
gtest_discover_tests(illum_gl_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ${ILLUM_GL_TEST_PROPERTIES} ${ILLUM_GTEST_SKIP})

# illum_cli_test(script gl|nogl [timeout]): tests/cli/<script>.sh as the ctest cli.<script>;
# `gl` for the scripts whose processes create GL contexts (ILLUM_GL_TEST_PROPERTIES).
function(illum_cli_test name kind)
  set(timeout 300)
  if(ARGC GREATER 2)
    set(timeout ${ARGV2})
  endif()
  add_test(NAME cli.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${name}.sh $<TARGET_FILE:illum>
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-tmp/cli-${name})
  if(kind STREQUAL "gl")
    set_tests_properties(cli.${name} PROPERTIES ${ILLUM_GL_TEST_PROPERTIES})
  endif()
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT ${timeout} SKIP_RETURN_CODE 77)
endfunction()
illum_cli_test(commands nogl)
illum_cli_test(interrupt nogl)
illum_cli_test(progress nogl 900)  # two soft-shadow renders: slow under the sanitizers
illum_cli_test(scene_errors nogl)
illum_cli_test(examples gl)
illum_cli_test(g3x gl)
illum_cli_test(g3x_freeglut gl)
illum_cli_test(g3x_glut gl)
illum_cli_test(gl_render gl)
illum_cli_test(viewer gl)
# The hostile-input and fault scripts run hundreds of processes (slow under the sanitizers).
illum_cli_test(faults gl 900)
illum_cli_test(hostile gl 900)

# A libg3x program built the CMake way (target_link_libraries(prog illum::g3x)), run headless.
add_executable(g3x_sphere_cmake ${CMAKE_CURRENT_SOURCE_DIR}/g3x/programs/sphere.c)
set_target_properties(g3x_sphere_cmake PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(g3x_sphere_cmake PRIVATE illum::g3x)
illum_defaults(g3x_sphere_cmake)
add_test(NAME g3x.cmake_build_runs_headless
         COMMAND ${CMAKE_COMMAND} -E env G3X_SNAPSHOT=${PROJECT_BINARY_DIR}/test-tmp/g3x-cmake.png
                 $<TARGET_FILE:g3x_sphere_cmake>)
set_tests_properties(g3x.cmake_build_runs_headless PROPERTIES ${ILLUM_GL_TEST_PROPERTIES})

# The portable core configured and built alone, as a project of its own, with every optional
# layer off and Embree, TBB, assimp and GLFW hidden from CMake (tests/portable/README.md).
add_test(NAME portable.core_builds_alone
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/portable/build_core_alone.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-tmp/portable)
set_tests_properties(portable.core_builds_alone PROPERTIES TIMEOUT 900)
# The same project compiled to WebAssembly with emscripten, run under node (skipped without).
add_test(NAME portable.core_builds_for_wasm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/portable/build_core_wasm.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-tmp/portable-wasm)
set_tests_properties(portable.core_builds_for_wasm PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)

# The web page (build-web/site, `make web`; docs/web.md) through its URL contract and
# `chromium --dump-dom` alone (no node packages): one scene, its model/components/shading
# variants and the refusals; the web.browser_* tests below cover every scene. Skipped without
# emscripten, chromium or the web build.
add_test(NAME web.page_draws_same_pixels
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web/web_pixels.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/test-tmp/web scenes/sphere.json)
# It runs `illum render --renderer gl` (a GL context: ILLUM_GL_TEST_PROPERTIES).
set_tests_properties(web.page_draws_same_pixels PROPERTIES ${ILLUM_GL_TEST_PROPERTIES})
set_tests_properties(web.page_draws_same_pixels PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
# The page in a real browser, driven by Playwright (tests/web/<name>.mjs under node; playwright-core
# from web/package-lock.json, `make test` runs npm ci --prefix web): the pixels of every scene,
# model, component and shading against `illum render` (page_pixels), the material, model and
# light controls against the formula (sliders), the probe (probe), dropped and opened scene files
# (drop), libg3x's mouse and keys (mouse_keys), the share link and PNG download
# (share_download), the site opened from a folder on disk (file_url), one-finger orbit and pinch
# zoom (touch). Each serves a copy of build-web/site on a free loopback port; skipped without
# node, chromium, the web build or web/node_modules.
find_program(ILLUM_NODE node)
foreach(name page_pixels sliders probe drop mouse_keys share_download file_url touch)
  if(ILLUM_NODE)
    add_test(NAME web.browser_${name}
             COMMAND ${ILLUM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/${name}.mjs ${PROJECT_SOURCE_DIR}
                     $<TARGET_FILE:illum> ${PROJECT_SOURCE_DIR}/build-web/site
                     ${PROJECT_BINARY_DIR}/test-tmp/web-${name})
  else()
    add_test(NAME web.browser_${name} COMMAND sh -c "echo 'SKIP: node not installed'; exit 77")
  endif()
  set_tests_properties(web.browser_${name} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()
# page_pixels runs `illum render --renderer gl` (a GL context: ILLUM_GL_TEST_PROPERTIES).
set_tests_properties(web.browser_page_pixels PROPERTIES ${ILLUM_GL_TEST_PROPERTIES})
set_tests_properties(web.browser_page_pixels PROPERTIES TIMEOUT 600)

# The web page's OBJ reader and assets (web/src, compiled natively here) against the desktop's
# loadMesh and fileAssets: the same meshes and messages (tests/web/obj_parity_test.cpp).
add_executable(web_obj_tests web/obj_parity_test.cpp ${PROJECT_SOURCE_DIR}/web/src/obj_reader.cpp
               ${PROJECT_SOURCE_DIR}/web/src/assets.cpp)
target_link_libraries(web_obj_tests PRIVATE illum::io GTest::gtest GTest::gtest_main)
target_include_directories(web_obj_tests PRIVATE ${PROJECT_SOURCE_DIR}/src
                           ${PROJECT_SOURCE_DIR}/web/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(web_obj_tests PRIVATE ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ILLUM_TEST_TMP="${PROJECT_BINARY_DIR}/test-tmp")
illum_defaults(web_obj_tests)
add_test(NAME web.obj_meshes_match_desktop COMMAND web_obj_tests)
set_tests_properties(web.obj_meshes_match_desktop PROPERTIES TIMEOUT 300)
# The same readers compiled to WebAssembly give the same meshes and images as natively, bit for
# bit (tests/web/assets_wasm.sh); skipped without emscripten, node or the web build.
add_executable(web_asset_digest web/asset_digest.cpp ${PROJECT_SOURCE_DIR}/web/src/obj_reader.cpp)
target_link_libraries(web_asset_digest PRIVATE illum::io)
target_include_directories(web_asset_digest PRIVATE ${PROJECT_SOURCE_DIR}/src
                           ${PROJECT_SOURCE_DIR}/web/src)
illum_defaults(web_asset_digest)
add_test(NAME web.assets_wasm_match_native
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web/assets_wasm.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:web_asset_digest> ${PROJECT_SOURCE_DIR}/build-web
                 ${PROJECT_BINARY_DIR}/test-tmp/web-assets-wasm)
set_tests_properties(web.assets_wasm_match_native PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# The Python module (python/, docs/python.md): each tests/python/test_<name>.py as the ctest
# python.<name>, run by tests/python/run.py with the package of the build tree on PYTHONPATH and
# the illum executable the arrays are compared with: render (the arrays equal illum render's
# PNGs, no copy), errors (located as the command line's), probe (SPEC's formulas by hand),
# interrupt (Ctrl-C, the GIL released), notebook (examples/python: the notebook under nbclient,
# the scripts). Skipped (77) without the module (ILLUM_WITH_PYTHON), pytest or NumPy.
foreach(name render errors probe interrupt notebook)
  if(TARGET _illum)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run.py
                     ${ILLUM_PYTHON_DIR} $<TARGET_FILE:illum> ${PROJECT_SOURCE_DIR}
                     ${PROJECT_BINARY_DIR}/test-tmp/python-${name} test_${name}.py)
  else()
    add_test(NAME python.${name}
             COMMAND sh -c "echo 'SKIP: no Python module (ILLUM_WITH_PYTHON is OFF)'; exit 77")
  endif()
  set_tests_properties(python.${name} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()
# render draws with the OpenGL renderer too (a GL context: ILLUM_GL_TEST_PROPERTIES).
set_tests_properties(python.render PROPERTIES ${ILLUM_GL_TEST_PROPERTIES})
set_tests_properties(python.render PROPERTIES TIMEOUT 600)

# Every C/C++ source formatted by .clang-format (make format fixes it).
add_test(NAME format.clang_format
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format.clang_format PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Fuzzing: the regression replays of tests/fuzz/regressions/ (one ctest per harness) and, with
# -DILLUM_FUZZ=ON (`make fuzz`), the libFuzzer harnesses. See tests/fuzz/README.md.
add_subdirectory(fuzz)
