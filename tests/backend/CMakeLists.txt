# tests/backend: glTF/GLB, Draco, PNG, 3MF/AMF back ends. backend_tests (GoogleTest) reads outputs back
# with tinygltf, Draco's decoder and stb_image; the CTest checks below run independent checkers
# from npm (Khronos glTF Validator, draco3d) on the files backend_fixture_writer makes.
# setup_node.sh installs them into the build folder; without node/npm those tests FAIL.
find_package(TinyGLTF REQUIRED)
find_package(draco REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(backend_test_meshes STATIC test_meshes.cpp)
target_link_libraries(backend_test_meshes PUBLIC bspcsg_runtime)
target_include_directories(backend_test_meshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

find_package(ZLIB REQUIRED)
add_executable(backend_tests backend_test.cpp mesh3mf_test.cpp)
# tinygltf comes compiled into bspcsg_backend (tinygltf_impl.cpp), Draco and stb as static
# archives, as bspcsg links them.
target_link_libraries(backend_tests PRIVATE bspcsg_backend backend_test_meshes
                      ${BSPCSG_STB_STATIC} draco::draco_static nlohmann_json::nlohmann_json
                      ZLIB::ZLIB GTest::gtest_main)
target_include_directories(backend_tests SYSTEM PRIVATE /usr/include/stb)
target_compile_definitions(backend_tests PRIVATE BSPCSG_BACKEND_DATA="${BSPCSG_TEST_DATA}/backend")
gtest_discover_tests(backend_tests DISCOVERY_TIMEOUT 60)

add_executable(backend_fixture_writer fixture_writer.cpp)
target_link_libraries(backend_fixture_writer PRIVATE bspcsg_backend backend_test_meshes)

set(node_dir ${CMAKE_CURRENT_BINARY_DIR}/node)
set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/out)
add_test(NAME BackendNode.Setup
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup_node.sh ${node_dir})
set_tests_properties(BackendNode.Setup PROPERTIES FIXTURES_SETUP backend_node TIMEOUT 600)
add_test(NAME BackendNode.WriteFixtures
         COMMAND backend_fixture_writer ${out_dir})
set_tests_properties(BackendNode.WriteFixtures PROPERTIES FIXTURES_SETUP backend_files
                     PASS_REGULAR_EXPRESSION "^0 failures")

function(backend_node_check name)
  add_test(NAME BackendNode.${name} COMMAND node ${node_dir}/check.mjs ${ARGN})
  set_tests_properties(BackendNode.${name} PROPERTIES
                       FIXTURES_REQUIRED "backend_node;backend_files" TIMEOUT 300)
endfunction()

# Every file backend_fixture_writer makes, by mesh: "<mesh>[_draco[_nonormals]].<glb|gltf>",
# "<mesh>[_normals].drc". Expected counts per mesh: points without normals, points with flat
# normals (vertices split per face plane), triangles.
# big = GridSlab(190): 72200 vertices, 73720 split vertices, 4*189^2 + 8*189 = 144396 triangles.
set(counts_cube 8 24 12)
set(counts_cube_alpha 8 24 12)
set(counts_tetra 4 12 4)
set(counts_big 72200 73720 144396)
set(counts_empty 0 0 0)
foreach(mesh cube cube_alpha tetra big empty)
  list(GET counts_${mesh} 0 points)
  list(GET counts_${mesh} 1 split_points)
  list(GET counts_${mesh} 2 faces)
  # Khronos validator: 0 errors, 0 warnings.
  foreach(variant "" _draco _draco_nonormals)
    foreach(ext glb gltf)
      if(variant STREQUAL "_draco_nonormals" AND ext STREQUAL "gltf")
        continue()
      endif()
      backend_node_check(Validate_${mesh}${variant}_${ext} validate
                         ${out_dir}/${mesh}${variant}.${ext})
    endforeach()
  endforeach()
  # draco3d: every Draco output decodes to the expected counts.
  backend_node_check(Drc_${mesh} drc ${out_dir}/${mesh}.drc ${points} ${faces})
  backend_node_check(Drc_${mesh}_normals drc ${out_dir}/${mesh}_normals.drc ${split_points}
                     ${faces})
  backend_node_check(GltfDraco_${mesh}_glb gltf-draco ${out_dir}/${mesh}_draco.glb ${faces})
  backend_node_check(GltfDraco_${mesh}_gltf gltf-draco ${out_dir}/${mesh}_draco.gltf ${faces})
  backend_node_check(GltfDraco_${mesh}_nonormals gltf-draco
                     ${out_dir}/${mesh}_draco_nonormals.glb ${faces})
endforeach()

