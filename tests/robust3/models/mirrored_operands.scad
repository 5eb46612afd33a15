// Mirrored / negatively scaled operands inside operations that build their own meshes:
// minkowski, hull, extrusions of mirrored 2D shapes, rotate_extrude of a mirrored profile with a
// hole, resize and projection of mirrored solids. Every result must stay outward-oriented.
$fn = 16;
minkowski() { cube(5); mirror([1, 0, 0]) cylinder(r1 = 2, r2 = 0, h = 3); }
translate([15, 0, 0]) hull() { scale([-1, 1, 1]) cube(3); mirror([0, 0, 1]) translate([2, 2, 0]) sphere(2); }
translate([30, 0, 0]) linear_extrude(3, twist = 30, slices = 4) mirror([1, 0]) polygon([[0, 0], [6, 0], [6, 2], [2, 2], [2, 6], [0, 6]]);
translate([45, 0, 0]) rotate_extrude() mirror([1, 0]) translate([-8, 0]) difference() { square(4); translate([2, 2]) circle(1); }
translate([0, 25, 0]) resize([8, 4, 2]) scale([-1, -1, 1]) cylinder(r1 = 3, r2 = 1, h = 5);
translate([15, 25, 0]) linear_extrude(2) projection() scale([1, -1, 1]) rotate([30, 20, 0]) cube([6, 4, 3]);
translate([30, 25, 0]) linear_extrude(2) offset(r = 1) scale([-1, 1]) square([5, 3]);
