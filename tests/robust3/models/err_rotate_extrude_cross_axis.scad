// rotate_extrude of a profile crossing the Z axis: OpenSCAD errors out.
rotate_extrude($fn = 16) translate([-2, 0]) square([5, 3]);
