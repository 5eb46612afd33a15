# backend/: glTF 2.0 (.gltf/.glb, tinygltf), Draco (.drc, KHR_draco_mesh_compression), the
# 3MF/AMF, the headless PNG renderer and SVG/DXF for 2D objects (library bspcsg_backend; public header backend.h).
find_package(TinyGLTF REQUIRED)
find_package(draco REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)

add_library(bspcsg_backend
  format.cpp
  output_file.cpp
  primitives.cpp
  draco_codec.cpp
  gltf_writer.cpp
  camera.cpp
  rasterizer.cpp
  render_png.cpp
  color_schemes.cpp
  shape2d_writers.cpp
  mesh3mf_writer.cpp
  zip_writer.cpp
  tinygltf_impl.cpp
)
target_include_directories(bspcsg_backend
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
# stb (libstb-dev) is third-party: SYSTEM keeps its warnings out of BSPCSG_STRICT builds.
target_include_directories(bspcsg_backend SYSTEM PRIVATE /usr/include/stb)
# Start-up cost decides the small models' times (a sample compiles in a few ms), and the dynamic
# loader's symbol lookups were most of it: libdraco.so alone needs ~2900 of them per run. So
# Draco and stb are linked from Debian's static archives and tinygltf is compiled in
# (tinygltf_impl.cpp); the shared objects are not loaded at all.
find_library(BSPCSG_STB_STATIC NAMES libstb.a stb REQUIRED)
target_link_libraries(bspcsg_backend
  PUBLIC bspcsg_runtime
  PRIVATE bspcsg_io ${BSPCSG_STB_STATIC} draco::draco_static nlohmann_json::nlohmann_json
          ZLIB::ZLIB)
get_target_property(tinygltf_include TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(bspcsg_backend SYSTEM PUBLIC ${tinygltf_include})
target_compile_definitions(bspcsg_backend PRIVATE BSPCSG_VERSION="${PROJECT_VERSION}")
