// A 600-vertex star minus nothing, swept by a 1000-gon: one convex sweep per star edge
// instead of 6e5 overlapping quads (minutes in Clipper).
n = 300;
linear_extrude(1) minkowski() {
  polygon([for (i = [0:2 * n - 1]) (i % 2 == 0 ? 10 : 5) * [cos(i * 180 / n), sin(i * 180 / n)]]);
  circle(1, $fn=1000);
}
