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
set(robust3_dir ${CMAKE_CURRENT_SOURCE_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${robust3_dir}/expected.json)
file(READ ${robust3_dir}/expected.json robust3_expected)
file(GLOB robust3_models CONFIGURE_DEPENDS ${robust3_dir}/models/*.scad)
foreach(model ${robust3_models})
  get_filename_component(name ${model} NAME_WE)
  string(JSON entry ERROR_VARIABLE missing GET "${robust3_expected}" ${name})
  if(missing)
    message(FATAL_ERROR "tests/robust3: models/${name}.scad has no entry in expected.json")
  endif()
  add_test(NAME robust3.${name}
    COMMAND ${Python3_EXECUTABLE} ${robust3_dir}/run_model.py $<TARGET_FILE:bspcsg> ${name}
            --tmp ${CMAKE_CURRENT_BINARY_DIR}/out/${name})
  # Bounded time is part of the check (hostile inputs must end with an error, never hang).
  set_tests_properties(robust3.${name} PROPERTIES TIMEOUT 60 LABELS robust3)
  string(JSON reason ERROR_VARIABLE none GET "${entry}" disabled)
  if(NOT none)
    set_tests_properties(robust3.${name} PROPERTIES DISABLED TRUE)
  endif()
endforeach()
