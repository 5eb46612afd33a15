# tests/eval: values, operators, builtin functions, the interpreter and the CSG DAG.
add_executable(eval_tests
  value_test.cpp
  builtins_test.cpp
  eval_test.cpp
  csg_test.cpp
  library_test.cpp
  parity_test.cpp
  hostile_test.cpp
)
target_link_libraries(eval_tests PRIVATE bspcsg_eval GTest::gtest_main)
target_compile_definitions(eval_tests PRIVATE BSPCSG_TEST_DATA="${BSPCSG_TEST_DATA}")
target_include_directories(eval_tests PRIVATE ${CMAKE_SOURCE_DIR}/compiler/eval ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(eval_tests DISCOVERY_TIMEOUT 60)
