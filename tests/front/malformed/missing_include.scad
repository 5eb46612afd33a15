// expect: 3:1: error: can't open include file 'does_not_exist.scad'
cube();
include <does_not_exist.scad>
sphere();
