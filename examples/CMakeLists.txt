# One program per feature; each writes its picture(s) into the working directory
# (examples/README.md lists them with their pictures).
set(examples
  00_first_picture 01_ambient 02_diffuse 03_specular 04_several_lights
  05_per_vertex_vs_per_pixel 06_overlays 07_shadows 08_soft_shadows 09_reflection
  10_refraction 11_texture 12_bump_map 13_normal_map)
foreach(name ${examples})
  add_executable(example_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(example_${name} PRIVATE illum::cpu illum::gl illum::window)
  illum_defaults(example_${name})
  # Where the examples find their textures (scenes/textures/).
  target_compile_definitions(example_${name} PRIVATE ILLUM_DATA_DIR="${PROJECT_SOURCE_DIR}/scenes")
  set_target_properties(example_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
endforeach()

# A course's libg3x program in C, built against the libg3x layer.
add_executable(example_14_libg3x_program ${CMAKE_CURRENT_SOURCE_DIR}/14_libg3x_program.c)
set_target_properties(example_14_libg3x_program PROPERTIES C_STANDARD 99
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
target_link_libraries(example_14_libg3x_program PRIVATE illum::g3x)
illum_defaults(example_14_libg3x_program)
