# tests/backend: glTF/GLB, Draco and PNG back ends. backend_tests (GoogleTest) reads outputs back
# with tinygltf, Draco's decoder and stb_image; the CTest checks below run independent checkers
# from npm (Khronos glTF Validator, draco3d) on the files backend_fixture_writer makes.
# setup_node.sh installs them into the build folder; without node/npm those tests FAIL.
find_package(TinyGLTF REQUIRED)
find_package(draco REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(backend_test_meshes STATIC test_meshes.cpp)
target_link_libraries(backend_test_meshes PUBLIC bspcsg_runtime)
target_include_directories(backend_test_meshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(backend_tests backend_test.cpp)
target_link_libraries(backend_tests PRIVATE bspcsg_backend backend_test_meshes TinyGLTF::TinyGLTF
                      draco::draco nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(backend_tests SYSTEM PRIVATE /usr/include/stb)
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

# Khronos validator: 0 errors, 0 warnings.
foreach(mesh cube cube_alpha tetra big empty)
  foreach(ext glb gltf)
    backend_node_check(Validate_${mesh}_${ext} validate ${out_dir}/${mesh}.${ext})
  endforeach()
endforeach()
foreach(file cube_draco.glb cube_draco.gltf tetra_draco.glb big_draco.glb
             cube_draco_nonormals.glb empty_draco.glb)
  string(REPLACE "." "_" id ${file})
  backend_node_check(Validate_${id} validate ${out_dir}/${file})
endforeach()

# draco3d: every Draco output decodes to the expected point and triangle counts.
# Without normals points are the mesh's vertices; with normals, vertices split per face plane.
# big = GridSlab(190): 72200 vertices, 4*189^2 + 8*189 = 144396 triangles; 73720 split vertices.
backend_node_check(Drc_empty drc ${out_dir}/empty.drc 0 0)
backend_node_check(Drc_cube drc ${out_dir}/cube.drc 8 12)
backend_node_check(Drc_cube_normals drc ${out_dir}/cube_normals.drc 24 12)
backend_node_check(Drc_tetra drc ${out_dir}/tetra.drc 4 4)
backend_node_check(Drc_tetra_normals drc ${out_dir}/tetra_normals.drc 12 4)
backend_node_check(Drc_big drc ${out_dir}/big.drc 72200 144396)
backend_node_check(Drc_big_normals drc ${out_dir}/big_normals.drc 73720 144396)
backend_node_check(GltfDraco_cube_glb gltf-draco ${out_dir}/cube_draco.glb 12)
backend_node_check(GltfDraco_cube_gltf gltf-draco ${out_dir}/cube_draco.gltf 12)
backend_node_check(GltfDraco_cube_nonormals gltf-draco ${out_dir}/cube_draco_nonormals.glb 12)
backend_node_check(GltfDraco_tetra gltf-draco ${out_dir}/tetra_draco.glb 4)
backend_node_check(GltfDraco_big gltf-draco ${out_dir}/big_draco.glb 144396)
