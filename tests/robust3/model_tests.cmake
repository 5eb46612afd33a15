# tests/robust3/model_tests.cmake — registers one CTest test per models/*.scad of a sweep folder,
# run by tests/robust3/run_model.py against that folder's expected.json (format: run_model.py's
# docstring). Used by tests/robust3 and tests/hostile4. Entries with "disabled" (a known bug,
# with the reason) are registered DISABLED; a model without an entry is a configure error.
function(bspcsg_model_tests label dir timeout)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dir}/expected.json)
  file(READ ${dir}/expected.json expected)
  file(GLOB models CONFIGURE_DEPENDS ${dir}/models/*.scad)
  foreach(model ${models})
    get_filename_component(name ${model} NAME_WE)
    string(JSON entry ERROR_VARIABLE missing GET "${expected}" ${name})
    if(missing)
      message(FATAL_ERROR "tests/${label}: models/${name}.scad has no entry in expected.json")
    endif()
    add_test(NAME ${label}.${name}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/robust3/run_model.py
              $<TARGET_FILE:bspcsg> ${name} --models ${dir}/models --expected ${dir}/expected.json
              --tmp ${CMAKE_CURRENT_BINARY_DIR}/out/${name})
    # Bounded time is part of the check (hostile inputs must end with an error, never hang).
    set_tests_properties(${label}.${name} PROPERTIES TIMEOUT ${timeout} LABELS ${label})
    string(JSON reason ERROR_VARIABLE none GET "${entry}" disabled)
    if(NOT none)
      set_tests_properties(${label}.${name} PROPERTIES DISABLED TRUE)
    endif()
  endforeach()
endfunction()
