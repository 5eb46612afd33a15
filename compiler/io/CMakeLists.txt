# io/: mesh file formats (STL, OFF, OBJ, PLY; 3MF and AMF read), closed-mesh validation and atomic output files
# (library bspcsg_io). The parsers and writers are our own: OpenMesh 9.0 (Debian 12) rounds
# every coordinate to float32 when reading and writing, which would make geometry comparisons
# measure the file format instead of the booleans.
add_library(bspcsg_io
  atomic_file.cpp
  mesh_check.cpp
  mesh_read.cpp
  mesh_read_xml.cpp
  xml_scan.cpp
  mesh_write.cpp
)
target_include_directories(bspcsg_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
find_package(ZLIB REQUIRED)
target_link_libraries(bspcsg_io PUBLIC bspcsg_runtime PRIVATE ZLIB::ZLIB)
