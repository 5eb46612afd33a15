// resize() with a negative and an all-zero new size (OpenSCAD: abs value; zero = unchanged).
resize([-5, 10, 0]) sphere(3);
translate([10, 0, 0]) resize([0, 0, 0]) cube(2);
