// Many small objects: a 20x20 grid of cylinders unioned onto a base plate.
union() {
  cube([42, 42, 1]);
  for (i = [0 : 19], j = [0 : 19]) translate([1.5 + i * 2, 1.5 + j * 2, 1]) cylinder(r = 0.7, h = 3, $fn = 8);
}
