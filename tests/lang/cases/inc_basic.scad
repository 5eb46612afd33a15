include <lib/shapes.scad>
echo(lib_value, lib_double(4), lib_uses_value());
lib_box(3);
