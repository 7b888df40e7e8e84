# A project of its own that takes illum as a subdirectory with every optional layer off, and
# builds a program on the portable core alone (build_core_alone.sh configures it).
cmake_minimum_required(VERSION 3.20)
project(illum_core_alone LANGUAGES CXX)
set(ILLUM_WITH_TBB OFF CACHE BOOL "")
set(ILLUM_WITH_IO OFF CACHE BOOL "")
set(ILLUM_WITH_EMBREE OFF CACHE BOOL "")
set(ILLUM_WITH_GL OFF CACHE BOOL "")
set(ILLUM_WITH_GLFW OFF CACHE BOOL "")
add_subdirectory(${ILLUM_SOURCE_DIR} illum)
add_executable(core_only core_only.cpp)
target_link_libraries(core_only PRIVATE illum::core)
