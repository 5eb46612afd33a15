# tests/fold2: cli/fold.cpp's folding — exact grid images of repeated instances (translations,
# mirrors), -j byte-identical outputs, progress reports, errors — through FoldDag directly.
add_executable(fold2_tests
  fold2_test.cpp
  ${CMAKE_SOURCE_DIR}/compiler/cli/fold.cpp
)
foreach(lib bspcsg_eval bspcsg_geom bspcsg_io Threads::Threads GTest::gtest_main)
  target_link_libraries(fold2_tests PRIVATE ${lib})
endforeach()
target_include_directories(fold2_tests PRIVATE ${CMAKE_SOURCE_DIR}/compiler
                           ${CMAKE_SOURCE_DIR}/compiler/cli ${CMAKE_SOURCE_DIR}/compiler/io
                           ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(fold2_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
