# tests/compare: models covering every geometry builtin, compiled by OpenSCAD 2021.01 (Debian's
# package, installed by scripts/setup.sh) and by bspcsg; `bspcsg diff` must find them equal to
# 1e-5 relative symmetric difference. (1e-5, not 1e-6: OpenSCAD 2021.01 writes OFF/STL with 6
# significant digits, which alone moves curved models' volumes by about 1e-6.)
# Known failures are kept visible as DISABLED (none now). oscad_old_example017 was: reading
# bspcsg's own output back was 1.4e-3 off (sub-grid slits snapped onto one plane with opposite
# orientations labelled a cell next to them wrongly), until such trees got their cells labelled
# by the snapped surface's winding number.
set(compare_disabled)
file(GLOB models CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.scad)
foreach(m ${models})
  get_filename_component(name ${m} NAME_WE)
  add_test(NAME compare.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare.sh $<TARGET_FILE:bspcsg> ${m}
                   ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(compare.${name} PROPERTIES TIMEOUT 300)
  if(name IN_LIST compare_disabled)
    set_tests_properties(compare.${name} PROPERTIES DISABLED TRUE)
  endif()
endforeach()
# SVG import (tests/compare/svg/*.scad with their drawings): OpenSCAD 2021.01's 3MF (6 decimals)
# against ours to 1e-6, and the same 2D vertex counts (svg_compare.sh). Stroked curves: 1e-4
# (libsvg truncates curve points to 1e-4 before offsetting them; the last bits of a point, which
# differ between the two evaluations, can move a miter join by 1e-3).
file(GLOB svg_models CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/svg/*.scad)
foreach(m ${svg_models})
  get_filename_component(name ${m} NAME_WE)
  set(tol 1e-6)
  if(name STREQUAL "strokes_curved")
    set(tol 1e-4)
  endif()
  add_test(NAME compare.svg_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/svg_compare.sh $<TARGET_FILE:bspcsg> ${m}
                   ${CMAKE_CURRENT_BINARY_DIR}/svg_out ${tol})
  set_tests_properties(compare.svg_${name} PROPERTIES TIMEOUT 120)
endforeach()
