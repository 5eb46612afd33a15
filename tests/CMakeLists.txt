# tests/: GoogleTest + CTest. Each area has its own subfolder with its own CMakeLists.txt.
find_package(GTest REQUIRED)
include(GoogleTest)
set(BSPCSG_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
foreach(area runtime front eval geom io backend cli lang)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
