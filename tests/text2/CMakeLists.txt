# tests/text2: text() (fontconfig + FreeType + HarfBuzz) against OpenSCAD 2021.01's own output:
# glyph vertices, areas and boxes of its SVG exports, the .csg text of the node, segment counts;
# surface(): .dat/PNG height maps, closed solids with analytic volumes, the .csg text;
# DXF import: entities, fragments, grid, layers, origin/scale, warnings, .csg lines.
add_executable(text2_tests
  text_test.cpp
  surface_test.cpp
  dxf_test.cpp
)
target_link_libraries(text2_tests PRIVATE bspcsg_eval bspcsg_geom GTest::gtest_main)
target_include_directories(text2_tests PRIVATE ${CMAKE_SOURCE_DIR}/compiler ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(text2_tests DISCOVERY_TIMEOUT 60)
