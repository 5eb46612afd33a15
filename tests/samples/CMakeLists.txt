# tests/samples: every sample model compiles to a closed manifold, deterministically.
file(GLOB samples CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/samples/*.bspcsg)
foreach(s ${samples})
  get_filename_component(name ${s} NAME_WE)
  add_test(NAME samples.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_sample.sh $<TARGET_FILE:bspcsg> ${s}
                   ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(samples.${name} PROPERTIES TIMEOUT 120)
endforeach()
add_test(NAME samples.parametric_box_defines
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_sample.sh $<TARGET_FILE:bspcsg>
                 ${CMAKE_SOURCE_DIR}/samples/parametric_box.bspcsg ${CMAKE_CURRENT_BINARY_DIR}/out_d
                 -D size=[60,40,25] -D wall=3)
