# Every *_test.cpp under tests/ goes into one GoogleTest binary; every tests/cli/*.sh is a
# ctest of its own, run with the path of the illum executable and the source tree.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE ILLUM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(illum_tests ${ILLUM_TEST_SOURCES})
target_link_libraries(illum_tests PRIVATE illum::core illum::gl PkgConfig::EPOXY GTest::gtest GTest::gtest_main)
target_include_directories(illum_tests PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(illum_tests PRIVATE
  ILLUM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  ILLUM_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp")
gtest_discover_tests(illum_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

file(GLOB ILLUM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${ILLUM_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name}
           COMMAND bash ${script} $<TARGET_FILE:illum> ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/test-tmp/cli-${name})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300)
endforeach()
