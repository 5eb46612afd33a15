include <lib/shapes.scad>
include <lib/shapes.scad>
echo(lib_value);
