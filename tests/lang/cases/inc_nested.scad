include <lib/nested.scad>
echo(nested_value, lib_double(nested_value));
