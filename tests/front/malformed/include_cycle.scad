// expect: 2:1: error: include cycle: include_cycle.scad -> include_cycle.scad
include <include_cycle.scad>
cube();
