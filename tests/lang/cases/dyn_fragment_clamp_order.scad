// A primitive clamps $fs, then $fa, below 0.01 with a warning each (OpenSCAD 2021.01 order);
// every primitive does, a square inside offset() or an extrusion too; text() does not.
$fa = 0.001;
sphere(1);
offset(r = 1) square(1);
linear_extrude(1, twist = 10) square(1);
cylinder(r = 1, h = 1, $fs = 0.001);
text("a");
cube(1, $fs = 0.005);
polygon([[0, 0], [1, 0], [0, 1]], $fa = 1, $fs = 0);
