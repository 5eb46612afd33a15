# backend/: glTF 2.0 (.gltf/.glb, tinygltf), Draco (.drc, KHR_draco_mesh_compression) and the
# headless PNG renderer (library bspcsg_backend; public header backend.h).
find_package(TinyGLTF REQUIRED)
find_package(draco REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(bspcsg_backend
  format.cpp
  output_file.cpp
  primitives.cpp
  draco_codec.cpp
  gltf_writer.cpp
  camera.cpp
  rasterizer.cpp
  render_png.cpp
)
target_include_directories(bspcsg_backend
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
# stb (libstb-dev) is third-party: SYSTEM keeps its warnings out of BSPCSG_STRICT builds.
target_include_directories(bspcsg_backend SYSTEM PRIVATE /usr/include/stb)
target_link_libraries(bspcsg_backend
  PUBLIC bspcsg_runtime
  PRIVATE bspcsg_io TinyGLTF::TinyGLTF draco::draco nlohmann_json::nlohmann_json)
target_compile_definitions(bspcsg_backend PRIVATE BSPCSG_VERSION="${PROJECT_VERSION}")
