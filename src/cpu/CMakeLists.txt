# illum::cpu: the CPU renderer, the reference (ray casting; with a scene's "raytrace" settings,
# a Whitted ray tracer), on Embree 3 and TBB; the course's figures; picking.
add_library(illum_cpu STATIC
  embree_scene.cpp    # the scene in Embree: exact spheres, triangle meshes
  figures.cpp         # the course's figures: shine, decomposition, falloff plot
  overlay_raster.cpp  # overlays drawn into the CPU renderer's pictures
  progress.cpp        # the progress bar
  render_png.cpp      # rendering straight into a PNG file, in bands
  renderer.cpp)       # the renderer: tiles, samples, shading, shadows, mirrors, glass
add_library(illum::cpu ALIAS illum_cpu)
illum_defaults(illum_cpu)
target_include_directories(illum_cpu PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(illum_cpu PUBLIC illum::io PRIVATE embree TBB::tbb Threads::Threads)
