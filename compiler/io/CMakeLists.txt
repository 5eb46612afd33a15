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
# separately.) AUTO: yes when the runtime's sources define Kernel::Kernel, FromMesh, Boolean and
# ToMesh. ON/OFF override the check.
set(BSPCSG_KERNEL_AVAILABLE AUTO CACHE STRING "Kernel implementation present: AUTO, ON or OFF")
if(BSPCSG_KERNEL_AVAILABLE STREQUAL "AUTO")
  get_target_property(_bspcsg_runtime_sources bspcsg_runtime SOURCES)
  get_target_property(_bspcsg_runtime_dir bspcsg_runtime SOURCE_DIR)
  set(_bspcsg_found "")
  foreach(_src IN LISTS _bspcsg_runtime_sources)
    if(NOT IS_ABSOLUTE "${_src}")
      set(_src "${_bspcsg_runtime_dir}/${_src}")
    endif()
    if(_src MATCHES "\\.cpp$" AND EXISTS "${_src}")
      file(READ "${_src}" _text)
      foreach(_fn "Kernel::Kernel(" "Kernel::FromMesh(" "Kernel::Boolean(" "Kernel::ToMesh(")
        string(FIND "${_text}" "${_fn}" _at)
        if(NOT _at EQUAL -1)
          list(APPEND _bspcsg_found "${_fn}")
        endif()
      endforeach()
    endif()
  endforeach()
  list(REMOVE_DUPLICATES _bspcsg_found)
  list(LENGTH _bspcsg_found _bspcsg_found_count)
  if(_bspcsg_found_count EQUAL 4)
    set(_bspcsg_have_kernel ON)
  else()
    set(_bspcsg_have_kernel OFF)
  endif()
else()
  set(_bspcsg_have_kernel ${BSPCSG_KERNEL_AVAILABLE})
endif()
message(STATUS "bspcsg: kernel implementation available: ${_bspcsg_have_kernel}")
set_property(GLOBAL PROPERTY BSPCSG_HAVE_KERNEL ${_bspcsg_have_kernel})
if(_bspcsg_have_kernel)
  target_compile_definitions(bspcsg_io INTERFACE BSPCSG_HAVE_KERNEL=1)
endif()
