# tests/text2: text() (fontconfig + FreeType + HarfBuzz) against OpenSCAD 2021.01's own output:
# glyph vertices, areas and boxes of its SVG exports, the .csg text of the node, segment counts;
# surface(): .dat/PNG height maps, closed solids with analytic volumes, the .csg text;
# DXF import: entities, fragments, grid, layers, origin/scale, warnings, .csg lines;
# SVG import: path data, shapes, transforms, units/viewBox, strokes, fill, errors, hostile files.
add_executable(text2_tests
  text_test.cpp
  surface_test.cpp
  dxf_test.cpp
  svg_test.cpp
)
target_link_libraries(text2_tests PRIVATE bspcsg_eval bspcsg_geom GTest::gtest_main)
target_include_directories(text2_tests PRIVATE ${CMAKE_SOURCE_DIR}/compiler ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(text2_tests DISCOVERY_TIMEOUT 60)
# The .csg lines of every text/surface/DXF/SVG form against OpenSCAD 2021.01 run live (as
# tests/compare does for geometry).
add_test(NAME text2.csg_vs_openscad
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/csg_vs_openscad.sh $<TARGET_FILE:bspcsg>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/csg_forms.scad ${CMAKE_CURRENT_BINARY_DIR}/csg)
set_tests_properties(text2.csg_vs_openscad PROPERTIES TIMEOUT 120)
