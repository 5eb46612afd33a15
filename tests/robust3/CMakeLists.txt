# tests/robust3: a robustness sweep of the bspcsg CLI on models it was not written against —
# real-world style projects (enclosures, gears, threads, hinges, text, lattices, libraries) and
# hostile inputs (syntax errors at EOF, binary garbage, deep nesting, runaway recursion, huge
# $fn and ranges, NaN/inf transforms, broken polyhedra, missing files). One test per model in
# models/, checked by run_model.py against expected.json: valid models must give a closed,
# consistently oriented 2-manifold with the recorded volume (OpenSCAD 2021.01's or analytic)
# and the recorded diagnostics; hostile ones exit 1 with the recorded first diagnostic line and
# leave an existing output file untouched. Entries with "disabled" are known bugs (DISABLED).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "tests/robust3: python3 not found, robustness tests not registered")
  return()
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/model_tests.cmake)
bspcsg_model_tests(robust3 ${CMAKE_CURRENT_SOURCE_DIR} 60)
