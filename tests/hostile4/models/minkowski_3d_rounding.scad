// Rounding a non-convex solid (1442 triangles) with sphere($fn=16): 1442 hulls of 384 sums,
// unioned by the kernel: 88 s and 1.3 GB (kMaxMinkowskiSums = 1e7 let 20x more through).
minkowski() { difference() { sphere(10, $fn=40); cube(10); } sphere(0.5, $fn=16); }
