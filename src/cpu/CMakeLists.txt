# illum::cpu: the CPU renderer, the reference (ray casting; with a scene's "raytrace" settings,
# a Whitted ray tracer): the core's tracer (illum/tracer.h) on Embree 3; the course's figures.
add_library(illum_cpu STATIC
  embree_scene.cpp    # the tracer's Embree backend: exact spheres, triangle meshes
  figures.cpp         # the course's figures: shine, decomposition, falloff plot
  progress.cpp        # the progress bar
  render_png.cpp      # rendering straight into a PNG file, in bands
  renderer.cpp)       # the renderer: the tracer on Embree, with a progress bar
add_library(illum::cpu ALIAS illum_cpu)
illum_defaults(illum_cpu)
target_include_directories(illum_cpu PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(illum_cpu PUBLIC illum::io PRIVATE embree Threads::Threads)
