# tests/io: mesh formats, closed-mesh checks and atomic output files (target io_tests).
add_executable(io_tests
  atomic_file_test.cpp
  mesh_check_test.cpp
  mesh_io_test.cpp
  hostile_io_test.cpp
  mesh_read_xml_test.cpp
)
find_package(ZLIB REQUIRED)
target_link_libraries(io_tests PRIVATE bspcsg_io ZLIB::ZLIB GTest::gtest_main)
target_include_directories(io_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(io_tests PRIVATE BSPCSG_TEST_DATA="${BSPCSG_TEST_DATA}")
gtest_discover_tests(io_tests DISCOVERY_TIMEOUT 60)
