use <missing_library.scad>
missing_module();
echo("after");
