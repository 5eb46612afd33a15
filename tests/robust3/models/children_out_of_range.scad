// children() with out-of-range indices (warnings, as OpenSCAD) and a range of indices.
module m() { children(0); children(5); children([0 : 2]); echo($children); }
m() { cube(1); translate([3, 0, 0]) sphere(1); }
