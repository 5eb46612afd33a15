include <lib/warn.scad>
echo(lib_bad());
lib_bad_module();
