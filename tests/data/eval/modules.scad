use <lib/util.scad>
$fn = 16;
module row(n, step = 5) { for (i = [0:n-1]) translate([i * step, 0, 0]) children(); }
module frame() { difference() { children(0); children([1:$children-1]); } }
row(3) peg(twice(2));
frame() { cube([10, 10, 2]); translate([5, 5, -1]) cylinder(r = 2, h = 4); sphere(1); }
intersection_for (a = [0, 45]) rotate(a) square(4, center = true);
linear_extrude(height = 4, twist = 90, slices = 8, scale = 0.5, center = true) circle(3);
rotate_extrude($fn = 24) translate([5, 0]) square([1, 2]);
mirror([0, 1, 0]) scale([1, 2, 3]) multmatrix([[1, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]) cube();
offset(delta = -0.5) square(3);
projection() sphere(3);
hull() for (p = [[0,0],[5,0],[0,5]]) translate(p) circle(1);
color("SteelBlue", 0.3) minkowski(convexity = 3) { cube(1); sphere(0.5, $fa = 6, $fs = 0.5); }
resize([10, 0, 0], auto = [true, true, false]) sphere(2);
render(convexity = 4) polyhedron(points = [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], faces = [[0,1,2],[0,3,1],[0,2,3],[1,3,2]]);
let (k = 2) if (k > 1) cube(k); else sphere(k);
echo(parent = parent_module(0));
module outer() inner();
module inner() echo(parent_module(0), parent_module(1), $parent_modules);
outer();
