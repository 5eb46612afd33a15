use <lib/shapes.scad>
echo(lib_double(21));
lib_box(1);
echo(lib_uses_value());
