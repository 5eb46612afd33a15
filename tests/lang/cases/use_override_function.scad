use <lib/shapes.scad>
function lib_double(x) = "local wins";
echo(lib_double(1));
