# tests/cli: runs the `bspcsg` binary for `boolean` and `diff` (target cli_tests).
# cli_io_test: usage and input errors. cli_boolean_test: booleans through the kernel.
add_executable(cli_tests
  cli_boolean_test.cpp
  cli_io_test.cpp
)
target_link_libraries(cli_tests PRIVATE bspcsg_io GTest::gtest_main)
target_include_directories(cli_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(cli_tests PRIVATE BSPCSG_EXE="$<TARGET_FILE:bspcsg>"
                                             BSPCSG_TEST_DATA="${BSPCSG_TEST_DATA}")
add_dependencies(cli_tests bspcsg)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)

# Real-mesh check against an independent implementation (PyPI manifold3d, installed into a venv
# under the build dir by setup_python.sh): spot and bunny ∪/−/∩ themselves shifted by
# (0.3, 0.1, 0). (xor is left out: A−B and B−A touch along edges, see cli_boolean_test.cpp.)
# Needs a working kernel and network access to PyPI, so it is OFF by default.
option(BSPCSG_REAL_MESH_TESTS "Compare bspcsg booleans of real meshes with manifold3d" ON)
if(BSPCSG_REAL_MESH_TESTS)
  find_package(Python3 COMPONENTS Interpreter)
  set(_venv ${CMAKE_BINARY_DIR}/pyvenv)
  if(Python3_Interpreter_FOUND)
    execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHON=${Python3_EXECUTABLE}
                            bash ${CMAKE_CURRENT_SOURCE_DIR}/setup_python.sh ${_venv}
                    RESULT_VARIABLE _venv_rc OUTPUT_QUIET ERROR_VARIABLE _venv_err)
  else()
    set(_venv_rc 1)
  endif()
  if(_venv_rc EQUAL 0)
    foreach(mesh spot bunny_closed_26k)
      foreach(op union difference intersection)
        set(_name CliRealMesh.${mesh}_${op})
        add_test(NAME ${_name}
                 COMMAND ${_venv}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/independent_volume.py
                         --bspcsg $<TARGET_FILE:bspcsg> --op ${op}
                         --mesh ${BSPCSG_TEST_DATA}/meshes/${mesh}.obj
                         --shift 0.3 0.1 0 --tolerance 1e-6
                         --workdir ${CMAKE_CURRENT_BINARY_DIR}/real_mesh_${mesh}_${op})
        set_tests_properties(${_name} PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "1 passed, 0 failed")
      endforeach()
    endforeach()
    # 3MF read back by lib3mf (strict): the colored sample, 5 colors (OpenSCAD's default first).
    add_test(NAME Cli3mf.assembly_reads_in_lib3mf
             COMMAND ${_venv}/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/validate_3mf.py
                     --bspcsg $<TARGET_FILE:bspcsg> --model ${CMAKE_SOURCE_DIR}/samples/assembly.bspcsg
                     --materials 5 --workdir ${CMAKE_CURRENT_BINARY_DIR}/lib3mf_assembly)
    set_tests_properties(Cli3mf.assembly_reads_in_lib3mf PROPERTIES TIMEOUT 120
                         PASS_REGULAR_EXPRESSION "1 passed, 0 failed")
  else()
    message(WARNING "BSPCSG_REAL_MESH_TESTS: python venv with manifold3d unavailable; "
                    "real-mesh tests not registered. ${_venv_err}")
  endif()
endif()
