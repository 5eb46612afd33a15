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

# Batch mode builds every sample as .glb and .gltf; the Khronos glTF Validator (npm, set up by
# tests/backend's BackendNode.Setup fixture) must report 0 errors and 0 warnings for each.
set(batch_out ${CMAKE_CURRENT_BINARY_DIR}/batch)
add_test(NAME samples.batch_glb
         COMMAND bspcsg build ${samples} --out-dir ${batch_out} --format glb)
add_test(NAME samples.batch_gltf
         COMMAND bspcsg build ${samples} --out-dir ${batch_out} --format gltf)
set_tests_properties(samples.batch_glb samples.batch_gltf PROPERTIES
                     FIXTURES_SETUP samples_batch TIMEOUT 600
                     PASS_REGULAR_EXPRESSION "built, 0 failed")
if(TARGET backend_tests)
  foreach(s ${samples})
    get_filename_component(name ${s} NAME_WE)
    foreach(ext glb gltf)
      add_test(NAME samples.validate_${name}_${ext}
               COMMAND node ${CMAKE_BINARY_DIR}/tests/backend/node/check.mjs validate
                       ${batch_out}/${name}.${ext})
      set_tests_properties(samples.validate_${name}_${ext} PROPERTIES
                           FIXTURES_REQUIRED "backend_node;samples_batch" TIMEOUT 300)
    endforeach()
  endforeach()
endif()
