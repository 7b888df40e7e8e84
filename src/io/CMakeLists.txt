# illum::io: files. Mesh import (assimp, behind strict readers of our own), images (stb),
# PNG streaming (zlib), outputs that appear whole or not at all, fonts for labels.
add_library(illum_io STATIC
  image_file.cpp      # PNG/JPEG output, written atomically
  image_read.cpp      # image files read with their size checked first (the web page's too)
  input_file.cpp      # opening regular files only, with their size
  mesh_file.cpp       # OBJ, PLY, STL, OFF... through assimp, validated first
  output_file.cpp     # illum::OutputFile: a temporary file renamed into place
  png_writer.cpp      # the streaming PNG encoder
  scene_files.cpp     # scene files from disk, with their meshes and images
  snapshot.cpp        # libg3x's snapshot names
  text.cpp)           # text and lines on images (stb_truetype, DejaVu)
add_library(illum::io ALIAS illum_io)
illum_defaults(illum_io)
target_include_directories(illum_io PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(illum_io PUBLIC illum::core PRIVATE assimp::assimp PkgConfig::STB ZLIB::ZLIB)
target_compile_definitions(illum_io PRIVATE ILLUM_FONT_DIR="${ILLUM_FONT_DIR}")
