# tests/cli2: `bspcsg MODEL` with several -o (one fold, every file written, depfile targets),
# --export-format, -j, failures that leave no file, the progress bar, 2D objects as .svg/.dxf, -p/-P parameter sets, OpenSCAD's
# PNG and --hardwarnings flags
# (target cli2_tests).
# cli2_outputs_test runs the binary; cli2_progress_test drives ProgressBar with a fake clock.
add_executable(cli2_tests
  cli2_outputs_test.cpp
  cli2_export2d_test.cpp
  cli2_paramset_test.cpp
  cli2_openscad_flags_test.cpp
  cli2_openscad_checks_test.cpp
  cli2_progress_test.cpp
  pty_util.h
  ${CMAKE_SOURCE_DIR}/compiler/cli/progress.cpp
)
target_link_libraries(cli2_tests PRIVATE bspcsg_io bspcsg_backend GTest::gtest_main)
target_include_directories(cli2_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/compiler)
target_compile_definitions(cli2_tests PRIVATE BSPCSG_EXE="$<TARGET_FILE:bspcsg>")
add_dependencies(cli2_tests bspcsg)
gtest_discover_tests(cli2_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# OpenSCAD 2021.01 (Debian's openscad, installed by scripts/setup.sh) re-imports our .svg/.dxf
# where it re-imports its own.
find_program(OPENSCAD_EXE openscad)
if(OPENSCAD_EXE)
  add_test(NAME Export2d.OpenscadReimportsSvgAndDxfLikeItsOwn
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/svg_dxf_openscad_reimport.sh
                   $<TARGET_FILE:bspcsg> ${CMAKE_CURRENT_BINARY_DIR}/svg_dxf_reimport)
  set_tests_properties(Export2d.OpenscadReimportsSvgAndDxfLikeItsOwn PROPERTIES TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "2 passed, 0 failed")
endif()
