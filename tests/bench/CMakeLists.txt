# tests/bench: the Naylor et al. 1990 baseline merge against Alg. 2, and a smoke run of the
# paper-tables benchmark (tables present; no timing asserted). Needs no mesh files.
add_executable(bench_tests
  naylor_test.cpp
  ${CMAKE_SOURCE_DIR}/bench/bench_core.cpp
  ${CMAKE_SOURCE_DIR}/bench/naylor.cpp
)
find_package(Boost REQUIRED)
target_link_libraries(bench_tests PRIVATE bspcsg_runtime Boost::headers GTest::gtest_main)
target_include_directories(bench_tests PRIVATE ${CMAKE_SOURCE_DIR}/bench ${CMAKE_SOURCE_DIR}/runtime/src)
gtest_discover_tests(bench_tests DISCOVERY_TIMEOUT 60)

if(BSPCSG_BENCH AND BSPCSG_COMPILER)
  add_test(NAME BenchPaper.SmallTablesPresent
           COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:bspcsg_bench_paper>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_paper_tables.cmake)
  set_tests_properties(BenchPaper.SmallTablesPresent PROPERTIES TIMEOUT 300)
endif()
