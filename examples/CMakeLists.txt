# One program per feature; each writes its picture(s) into the working directory.
file(GLOB ILLUM_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ILLUM_EXAMPLES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(example_${name} ${src})
  target_link_libraries(example_${name} PRIVATE illum::gl)
  # Where the examples find their textures (scenes/textures/).
  target_compile_definitions(example_${name} PRIVATE ILLUM_DATA_DIR="${CMAKE_SOURCE_DIR}/scenes")
  set_target_properties(example_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
endforeach()
