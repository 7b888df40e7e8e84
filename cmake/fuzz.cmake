# Initial cache of the fuzzing build (build-fuzz/, `make fuzz`; tests/fuzz/README.md):
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -C cmake/fuzz.cmake
# Every source of the project is compiled with libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link) and, through ILLUM_SANITIZE, AddressSanitizer + UBSan (undefined
# behaviour aborts); asserts stay on (a failed assert is a finding). tests/fuzz/CMakeLists.txt
# adds the harness executables, linked with -fsanitize=fuzzer. Only the harness targets need
# to build (`cmake --build build-fuzz --target fuzzers`).
set(CMAKE_C_COMPILER clang-14 CACHE STRING "C compiler of the fuzzing build")
set(CMAKE_CXX_COMPILER clang++-14 CACHE STRING "C++ compiler of the fuzzing build")
set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type")
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g -fno-omit-frame-pointer" CACHE STRING "")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g -fno-omit-frame-pointer" CACHE STRING "")
set(CMAKE_C_FLAGS "-fsanitize=fuzzer-no-link" CACHE STRING "")
set(CMAKE_CXX_FLAGS "-fsanitize=fuzzer-no-link" CACHE STRING "")
set(ILLUM_SANITIZE ON CACHE BOOL "")
set(ILLUM_FUZZ ON CACHE BOOL "")
set(ILLUM_BUILD_TESTS ON CACHE BOOL "")  # tests/fuzz/ is reached through tests/
set(ILLUM_BUILD_BENCH OFF CACHE BOOL "")
set(ILLUM_BUILD_EXAMPLES OFF CACHE BOOL "")
