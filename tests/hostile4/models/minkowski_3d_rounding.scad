// Rounding a non-convex solid (sphere($fn=60) minus a cube) with
// sphere($fn=16): ~8e5 vertex sums in the convex patches' hulls, beyond kMaxMinkowskiPieceSums
// (at $fn=40 it is 3.6e5 sums and 25 s; one hull per triangle took 88 s there).
minkowski() { difference() { sphere(10, $fn=60); cube(10); } sphere(0.5, $fn=16); }
