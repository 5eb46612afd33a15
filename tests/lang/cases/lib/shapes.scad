// Helper for the include/use cases: a variable, a function, a module and a top-level echo.
lib_value = 42;
function lib_double(x) = x * 2;
function lib_uses_value() = lib_value;
module lib_box(s) echo(str("lib_box ", s));
echo("shapes.scad top level");
