// Point indices of polygon paths and polyhedron faces, read as OpenSCAD 2021.01 reads them:
// as numbers (an index that is none is 0), converted to unsigned int (polygon) or size_t
// (polyhedron) the way its x86-64 build does, so -1 is an out-of-bounds 4294967295 and
// 4294967298 is index 2. Points that are no list are no points, silently, and fewer than 3
// points are an empty shape (no error); paths = [] is no paths.
linear_extrude(1) polygon([[0, 0], [2, 0], [2, 2], [0, 2]], paths = [[0, "x", 1, 2, 3]]);
translate([3, 0, 0]) linear_extrude(1)
  polygon([[0, 0], [2, 0], [2, 2], [0, 2]], paths = [[0, 1, 4294967298, 3]]);
translate([6, 0, 0]) linear_extrude(1)
  polygon([[0, 0], [2, 0], [2, 2], [0, 2]], paths = [[0, 1, 2, -1, 3]]);
translate([9, 0, 0]) polyhedron([[0, 0, 0], [2, 0, 0], [0, 2, 0], [0, 0, 2]],
                                [[0, 1, 2], [undef, 3, 1], [0, 2, 3], [1, 3, 2]]);
translate([12, 0, 0]) linear_extrude(1) polygon(points = "x");
translate([12, 0, 0]) linear_extrude(1) polygon(points = [[0, 0], [1, 0], [0, 1]], paths = 5);
translate([15, 0, 0]) linear_extrude(1) polygon([for (p = []) p]);
translate([15, 0, 0]) linear_extrude(1) polygon([[0, 0], [1, 0]]);
translate([15, 0, 0]) linear_extrude(1) polygon([[0, 0], [1, 0], [0, 1]], paths = []);
