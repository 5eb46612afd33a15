// include<> a local library: top-level cube and lib_wall come along.
include <lib/robust_lib.scad>
$fn = 20;
translate([5, 0, 0]) lib_tube(4, 6);
echo(wall = lib_wall);
