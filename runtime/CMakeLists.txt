# runtime/: the exact geometry kernel (library bspcsg_runtime).
add_library(bspcsg_runtime
  src/mesh.cpp
)
target_include_directories(bspcsg_runtime
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bspcsg_runtime PUBLIC Threads::Threads)
