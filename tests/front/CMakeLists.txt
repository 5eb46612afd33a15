# tests/front: lexer, parser, diagnostics and source-manager tests (target front_tests).
add_executable(front_tests
  test_util.cpp
  lexer_test.cpp
  parser_test.cpp
  malformed_test.cpp
  limits_test.cpp
  source_test.cpp
  fuzz_test.cpp
  models_test.cpp
  grammar_test.cpp
)
target_link_libraries(front_tests PRIVATE bspcsg_front GTest::gtest_main)
target_include_directories(front_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(front_tests PRIVATE
  BSPCSG_FRONT_MALFORMED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/malformed"
  BSPCSG_GRAMMAR_FILE="${CMAKE_CURRENT_SOURCE_DIR}/../../grammar/bspcsg.ebnf"
  BSPCSG_PARSER_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}/../../compiler/front/parser.cpp")
gtest_discover_tests(front_tests TEST_PREFIX "front." DISCOVERY_TIMEOUT 60)
