# tests/hostile4: hostile inputs found by a fourth robustness sweep — evaluation that exhausted the
# stack within kMaxCallDepth, values nested a million deep or sharing 2^60 elements, lists and
# scopes that grew without bound, a model too small for any grid, zip bombs and binary names in
# 3MF/AMF files. One CTest test per models/*.scad, run by tests/robust3/run_model.py against
# expected.json (exit 1, the exact first error line, an existing output file left untouched);
# hostile4_tests (gtest) for what a script cannot express (mesh files built by the test, passed
# to import() and to `bspcsg boolean`; command lines naming one file twice). Label hostile4.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  include(${CMAKE_SOURCE_DIR}/tests/robust3/model_tests.cmake)
  # Bounded time and memory are part of the check: each model used to crash, hang or grow.
  bspcsg_model_tests(hostile4 ${CMAKE_CURRENT_SOURCE_DIR} 120)
else()
  message(WARNING "tests/hostile4: python3 not found, model tests not registered")
endif()

find_package(ZLIB REQUIRED)
add_executable(hostile4_tests hostile4_cli_test.cpp hostile4_mesh_test.cpp)
target_link_libraries(hostile4_tests PRIVATE bspcsg_io ZLIB::ZLIB GTest::gtest_main)
target_include_directories(hostile4_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/tests/cli)
target_compile_definitions(hostile4_tests PRIVATE BSPCSG_EXE="$<TARGET_FILE:bspcsg>")
add_dependencies(hostile4_tests bspcsg)
gtest_discover_tests(hostile4_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS hostile4 TIMEOUT 120)
