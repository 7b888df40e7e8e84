# One program per feature; each writes its picture(s) into the working directory.
file(GLOB ILLUM_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ILLUM_EXAMPLES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(example_${name} ${src})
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
