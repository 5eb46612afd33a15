// include<> of a library that is not there (bspcsg: an error by design).
include <lib/not_here.scad>
cube(1);
