// 2D minkowski() of two 10000-gons: OpenSCAD's convolution makes 10^8 quads (9 GB after 30 s,
// still growing); two convex operands are now the merge of their edge cycles (0.01 s).
linear_extrude(1) minkowski() { circle(10, $fn=10000); circle(5, $fn=10000); }
