// use<> a local library: its modules and functions, not its top-level cube or variables.
use <lib/robust_lib.scad>
$fn = 24;
lib_array(3, 12) lib_tube(5, lib_sum([2, 3, 5]), wall = 1);
