# tests/mcad: real-world library code. Small models use/include the MCAD library (Debian's
# openscad-mcad, LGPL, installed by scripts/setup.sh into /usr/share/openscad/libraries, which
# bspcsg searches as OpenSCAD does) and are checked against OpenSCAD 2021.01 by mcad_test.sh:
#   mcad.<name>           geometry, OpenSCAD's OFF vs bspcsg's to 1e-5 (tests/compare/compare.sh)
#   mcad.messages.<name>  ECHO/WARNING/DEPRECATED lines equal to OpenSCAD's (tests/lang runner)
#   mcad.depfile.<name>   `-d` lists the MCAD files OpenSCAD's own depfile lists
# Without MCAD every test fails with a message saying so (never a skip).
# Known failures are kept visible as DISABLED (none now). trochoids_demo, lego_options and
# gears_demo were, until meshes whose snapped faces disagree with their tree got their cells
# labelled by the surface's winding number: their read-backs were 2.1e-5 / 5.7e-5 / 1.1e-5 off.
set(mcad_disabled)
# Models whose MCAD file includes others (units, materials, math, curves...): depfile checked.
set(mcad_depfile bearing multiply screw_auger servos stepper motors bitmap_name_tag utilities)
if(NOT EXISTS /usr/share/openscad/libraries/MCAD/involute_gears.scad AND NOT DEFINED ENV{OPENSCADPATH})
  message(WARNING "tests/mcad: MCAD not found in /usr/share/openscad/libraries: the mcad.* tests "
                  "will fail (scripts/setup.sh installs openscad-mcad)")
endif()
set(mcad_script ${CMAKE_CURRENT_SOURCE_DIR}/mcad_test.sh)
set(mcad_out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(GLOB models CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.scad)
foreach(m ${models})
  get_filename_component(name ${m} NAME_WE)
  add_test(NAME mcad.${name}
           COMMAND ${mcad_script} geometry $<TARGET_FILE:bspcsg> ${m} ${mcad_out})
  add_test(NAME mcad.messages.${name}
           COMMAND ${mcad_script} messages $<TARGET_FILE:bspcsg> ${m} ${mcad_out})
  set_tests_properties(mcad.${name} mcad.messages.${name} PROPERTIES TIMEOUT 300 LABELS mcad)
  if(name IN_LIST mcad_disabled)
    set_tests_properties(mcad.${name} PROPERTIES DISABLED TRUE)
  endif()
  if(name IN_LIST mcad_depfile)
    add_test(NAME mcad.depfile.${name}
             COMMAND ${mcad_script} depfile $<TARGET_FILE:bspcsg> ${m} ${mcad_out})
    set_tests_properties(mcad.depfile.${name} PROPERTIES TIMEOUT 120 LABELS mcad)
  endif()
endforeach()
