# illum::core, the portable core: the model and everything needed to state a scene and light it
# (GLM and the standard library only; it compiles with emscripten), and the CPU renderer's
# tracer on a portable BVH. TBB is optional, for illum::parallelFor.
add_library(illum_core STATIC
  bvh.cpp             # a bounding volume hierarchy over boxes (binned SAH)
  bvh_scene.cpp       # the tracer's portable intersection backend: the scene under one BVH
  camera.cpp          # the camera: spherical position, fovy, pixel rays
  decimal.cpp         # the shortest decimal of a number, for messages
  image.cpp           # float and 8-bit images, clamping and rounding
  interaction.cpp     # libg3x's mouse conventions: orbit, zoom, pan, light moves
  intersect.cpp       # exact ray/sphere and ray/triangle intersections
  json_value.cpp      # a JSON reader that keeps line:column for every value
  log.cpp             # the library's messages, handed to the application's handler
  material.cpp        # materials and their OpenGL mapping
  mesh.cpp            # triangle meshes
  model.cpp           # the four illumination models over a scene's lights
  overlay.cpp         # lines, arrows and points drawn over a picture
  overlay_raster.cpp  # overlays rasterised into traced pictures, as OpenGL draws lines
  parallel.cpp        # illum::parallelFor
  picker.cpp          # which surface point a ray meets (the viewer's probe), on the BVH
  portable_render.cpp # the CPU renderer's pictures on the portable backend (the web page)
  primitives.cpp      # generated spheres, cubes, tori, planes...
  scene.cpp           # scenes: objects, lights, camera
  scene_file.cpp      # the JSON scene format: the scene built from its keys
  scene_values.cpp    # the scene format's typed values and illum's numeric range
  texture.cpp         # texture sampling
  tracer.cpp          # the tracer's backend-free parts (the template is illum/tracer.h)
  transform.cpp       # object transforms
  world_geometry.cpp) # the scene's surfaces in world space and the surface points of hits
add_library(illum::core ALIAS illum_core)
illum_defaults(illum_core)
target_include_directories(illum_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(illum_core PUBLIC glm::glm)
target_compile_features(illum_core PUBLIC cxx_std_17)
if(EMSCRIPTEN)
  # Errors are exceptions (InputError with its location): emscripten ignores them by default.
  target_compile_options(illum_core PUBLIC -fexceptions)
  target_link_options(illum_core PUBLIC -fexceptions)
endif()
if(ILLUM_WITH_TBB)
  target_link_libraries(illum_core PRIVATE TBB::tbb)
  target_compile_definitions(illum_core PRIVATE ILLUM_WITH_TBB=1)
endif()
