# runtime/: the exact geometry kernel (library bspcsg_runtime).
find_package(Boost REQUIRED)
add_library(bspcsg_runtime
  src/mesh.cpp
  src/geometry.cpp
  src/bsp.cpp
  src/region.cpp
  src/faces.cpp
  src/build.cpp
  src/merge.cpp
  src/boundary.cpp
  src/extract.cpp
  src/assemble.cpp
  src/cells.cpp
  src/winding.cpp
  src/kernel.cpp
)
target_include_directories(bspcsg_runtime
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bspcsg_runtime PUBLIC Threads::Threads PRIVATE Boost::headers)
