# Fuzzing (tests/fuzz/README.md).
#
# Always: each harness compiled with replay_main.cpp into an ordinary program,
# fuzz_replay_<harness>, and one ctest per harness, fuzz.replay.<harness>, that replays every
# file of tests/fuzz/regressions/<harness>/ (passing when none crashes, hangs or throws
# anything but InputError; an empty folder passes).
#
# With -DILLUM_FUZZ=ON (clang only; `make fuzz` configures build-fuzz/ with
# cmake/fuzz.cmake): the libFuzzer executables <harness>, linked with -fsanitize=fuzzer,
# and the target `fuzzers` that builds them all. The project's sources are instrumented by
# the flags of cmake/fuzz.cmake (-fsanitize=fuzzer-no-link plus ILLUM_SANITIZE's ASan + UBSan).

option(ILLUM_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang)" OFF)

set(ILLUM_FUZZ_HARNESSES fuzz_scene fuzz_scene_gen fuzz_scene_gl fuzz_mesh fuzz_image fuzz_g3x)
set(ILLUM_FUZZ_LIBS_fuzz_scene illum::cpu)
set(ILLUM_FUZZ_LIBS_fuzz_scene_gen illum::cpu)
set(ILLUM_FUZZ_LIBS_fuzz_scene_gl illum::cpu illum::gl)
set(ILLUM_FUZZ_LIBS_fuzz_mesh illum::cpu)
set(ILLUM_FUZZ_LIBS_fuzz_image illum::io illum::g3x)
set(ILLUM_FUZZ_LIBS_fuzz_g3x illum::g3x)

function(illum_fuzz_target target harness)
  target_link_libraries(${target} PRIVATE ${ILLUM_FUZZ_LIBS_${harness}})
  illum_defaults(${target})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE ILLUM_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")
endfunction()

foreach(harness ${ILLUM_FUZZ_HARNESSES})
  add_executable(fuzz_replay_${harness} ${CMAKE_CURRENT_SOURCE_DIR}/${harness}.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
  illum_fuzz_target(fuzz_replay_${harness} ${harness})
  add_test(NAME fuzz.replay.${harness}
           COMMAND fuzz_replay_${harness} --timeout=30
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${harness})
  # Under the sanitizers (make asan): the leak suppressions of third-party libraries; the
  # processes of the GL replay create GL contexts, where leak checking is off as for the other
  # GL tests (Mesa keeps allocations for the life of the process).
  set(environment "ILLUM_FUZZ_TMP=${PROJECT_BINARY_DIR}/test-tmp"
                  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  if(ILLUM_SANITIZE AND harness STREQUAL "fuzz_scene_gl")
    list(APPEND environment "ASAN_OPTIONS=detect_leaks=0")
  endif()
  set_tests_properties(fuzz.replay.${harness} PROPERTIES TIMEOUT 600 ENVIRONMENT "${environment}")
endforeach()

if(ILLUM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ILLUM_FUZZ needs clang (libFuzzer): configure with "
                        "CC=clang-14 CXX=clang++-14 and -C cmake/fuzz.cmake, as `make fuzz` does")
  endif()
  add_custom_target(fuzzers)
  foreach(harness ${ILLUM_FUZZ_HARNESSES})
    add_executable(${harness} ${CMAKE_CURRENT_SOURCE_DIR}/${harness}.cpp)
    illum_fuzz_target(${harness} ${harness})
    target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers ${harness})
  endforeach()
endif()
