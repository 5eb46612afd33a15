# io/: mesh file formats (STL, OFF, OBJ, PLY), closed-mesh validation and atomic output files
# (library bspcsg_io). The parsers and writers are our own: OpenMesh 9.0 (Debian 12) rounds
# every coordinate to float32 when reading and writing, which would make geometry comparisons
# measure the file format instead of the booleans.
add_library(bspcsg_io
  atomic_file.cpp
  mesh_check.cpp
  mesh_read.cpp
  mesh_write.cpp
)
target_include_directories(bspcsg_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(bspcsg_io PUBLIC bspcsg_runtime)

# Does bspcsg_runtime implement the Kernel yet? (kernel.h is fixed; its implementation lands
# separately.) AUTO: yes when the runtime library lists a source file named kernel*.cpp.
set(BSPCSG_KERNEL_AVAILABLE AUTO CACHE STRING "Kernel implementation present: AUTO, ON or OFF")
if(BSPCSG_KERNEL_AVAILABLE STREQUAL "AUTO")
  get_target_property(_bspcsg_runtime_sources bspcsg_runtime SOURCES)
  set(_bspcsg_have_kernel OFF)
  foreach(_src IN LISTS _bspcsg_runtime_sources)
    get_filename_component(_name "${_src}" NAME)
    if(_name MATCHES "^kernel.*\\.cpp$")
      set(_bspcsg_have_kernel ON)
    endif()
  endforeach()
else()
  set(_bspcsg_have_kernel ${BSPCSG_KERNEL_AVAILABLE})
endif()
set_property(GLOBAL PROPERTY BSPCSG_HAVE_KERNEL ${_bspcsg_have_kernel})
if(_bspcsg_have_kernel)
  target_compile_definitions(bspcsg_io INTERFACE BSPCSG_HAVE_KERNEL=1)
endif()
