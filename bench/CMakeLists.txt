# Benchmarks and the POV-Ray comparison (docs/performance.md).
# The top-level CMakeLists adds this folder when Google Benchmark is found.
#
#   scene_to_pov  illum scene file -> equivalent POV-Ray 3.7 scene
#   image_diff    per-pixel agreement of two PNGs
#   illum_bench   Google Benchmark: illum::render of the bench scenes at 1920x1080, BVH build
#
# bench/compare_povray.sh BUILD_DIR runs the side-by-side comparison with hyperfine.

add_executable(scene_to_pov scene_to_pov.cpp)
target_link_libraries(scene_to_pov PRIVATE illum::io)
illum_program(scene_to_pov)

add_executable(image_diff image_diff.cpp)
target_link_libraries(image_diff PRIVATE illum::io)
illum_program(image_diff)

if(TARGET benchmark::benchmark)
  add_executable(illum_bench render_bench.cpp)
  target_link_libraries(illum_bench PRIVATE illum::cpu illum::gl benchmark::benchmark Threads::Threads)
  target_include_directories(illum_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
  illum_program(illum_bench)
  target_compile_definitions(illum_bench PRIVATE
    ILLUM_BENCH_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
endif()

# gl_bench: frame times of the OpenGL renderer against a minimal GL program (same shader,
# same buffers) and against libg3x-style immediate mode (glBegin/glEnd, fixed function).
# Plain main, no Google Benchmark; bench/compare_gl.sh BUILD_DIR runs it.
add_executable(gl_bench gl_bench.cpp)
target_include_directories(gl_bench PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(gl_bench PRIVATE illum::cpu illum::gl)
illum_program(gl_bench)

# embree_raw: replays illum's Whitted ray tree on a scene, times Embree's traversal alone on
# those rays and the whole illum::render, and prints both rates (docs/performance.md, "Ray
# tracing"). Uses the private header src/cpu/embree_scene.h and the core's illum/optics.h.
# bench/compare_povray_rt.sh BUILD_DIR runs it beside the POV-Ray comparison.
add_executable(embree_raw embree_raw.cpp)
target_include_directories(embree_raw PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(embree_raw PRIVATE illum::cpu embree TBB::tbb)
illum_program(embree_raw)

# gl_frames: the native frame time of the OpenGL renderer on a scene file, as the web page
# draws a frame (draw, float readback, to8bit), for bench/web/run.sh (docs/performance.md,
# "The web page").
add_executable(gl_frames web/gl_frames.cpp)
target_link_libraries(gl_frames PRIVATE illum::gl illum::io)
illum_program(gl_frames)
