use <lib/shapes.scad>
echo(lib_value);
