# tests/**/*_test.cpp go into two GoogleTest binaries: illum_gl_tests (tests/parity/, which
# need an OpenGL context, headless through EGL) and illum_tests (everything else). Every
# tests/cli/*.sh is a ctest of its own, run with the illum executable, the source tree and a
# scratch folder.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE ILLUM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB_RECURSE ILLUM_GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parity/*_test.cpp)
file(GLOB_RECURSE ILLUM_G3X_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/g3x/*_test.cpp)
list(REMOVE_ITEM ILLUM_TEST_SOURCES ${ILLUM_GL_TEST_SOURCES} ${ILLUM_G3X_TEST_SOURCES})

# Mesa's llvmpipe keeps a few allocations of its JIT threads for the life of the process; under
# the sanitizers, leak checking is off for the processes that create a GL context (memory
# errors are still checked there), and on for everything else.
set(ILLUM_GL_TEST_PROPERTIES TIMEOUT 300)
if(ILLUM_SANITIZE)
  list(APPEND ILLUM_GL_TEST_PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()

foreach(binary illum_tests illum_gl_tests)
  if(binary STREQUAL "illum_tests")
    add_executable(${binary} ${ILLUM_TEST_SOURCES})
  else()
    add_executable(${binary} ${ILLUM_GL_TEST_SOURCES})
    target_link_libraries(${binary} PRIVATE PkgConfig::EPOXY)
  endif()
  target_link_libraries(${binary} PRIVATE illum::core illum::gl GTest::gtest GTest::gtest_main)
  target_include_directories(${binary} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${binary} PRIVATE
    ILLUM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ILLUM_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp")
endforeach()
gtest_discover_tests(illum_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The libg3x layer's own tests link libg3x.so only (it contains the other libraries).
add_executable(g3x_tests ${ILLUM_G3X_TEST_SOURCES})
target_link_libraries(g3x_tests PRIVATE illum::g3x GTest::gtest GTest::gtest_main)
gtest_discover_tests(g3x_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
gtest_discover_tests(illum_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${ILLUM_GL_TEST_PROPERTIES})

file(GLOB ILLUM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${ILLUM_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name}
           COMMAND bash ${script} $<TARGET_FILE:illum> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/test-tmp/cli-${name})
  # The scripts whose processes create GL contexts (see ILLUM_GL_TEST_PROPERTIES).
  if(name STREQUAL "viewer" OR name STREQUAL "examples" OR name MATCHES "^(g3x|gl|faults|hostile)")
    set_tests_properties(cli.${name} PROPERTIES ${ILLUM_GL_TEST_PROPERTIES})
  else()
    set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300)
  endif()
endforeach()

# The hostile-input and fault scripts run hundreds of processes (slow under the sanitizers).
set_tests_properties(cli.faults cli.hostile PROPERTIES TIMEOUT 900)

# A libg3x program built the CMake way (target_link_libraries(prog illum::g3x)), run headless.
add_executable(g3x_sphere_cmake ${CMAKE_CURRENT_SOURCE_DIR}/g3x/programs/sphere.c)
set_target_properties(g3x_sphere_cmake PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(g3x_sphere_cmake PRIVATE illum::g3x)
add_test(NAME g3x.cmake_build_runs_headless
         COMMAND ${CMAKE_COMMAND} -E env G3X_SNAPSHOT=${CMAKE_BINARY_DIR}/test-tmp/g3x-cmake.png
                 $<TARGET_FILE:g3x_sphere_cmake>)
set_tests_properties(g3x.cmake_build_runs_headless PROPERTIES ${ILLUM_GL_TEST_PROPERTIES})

# Fuzzing: the regression replays of tests/fuzz/regressions/ (one ctest per harness) and, with
# -DILLUM_FUZZ=ON (`make fuzz`), the libFuzzer harnesses. See tests/fuzz/README.md.
add_subdirectory(fuzz)
