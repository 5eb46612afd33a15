# tests/runtime: kernel tests.
add_executable(runtime_tests
  mesh_test.cpp
  boolean_test.cpp
  differential_test.cpp
  exact_test.cpp
  winding_test.cpp
)
target_link_libraries(runtime_tests PRIVATE bspcsg_runtime GTest::gtest_main)
target_include_directories(runtime_tests PRIVATE ${CMAKE_SOURCE_DIR}/runtime/src ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(runtime_tests PRIVATE BSPCSG_TEST_DATA="${BSPCSG_TEST_DATA}")
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60)
