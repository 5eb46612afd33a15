// Two non-convex 200-vertex stars: 40000 quads for Clipper (over 60 s; 19600 quads take 16 s).
n = 100;
minkowski() {
  polygon([for (i = [0:2 * n - 1]) (i % 2 == 0 ? 10 : 5) * [cos(i * 180 / n), sin(i * 180 / n)]]);
  polygon([for (i = [0:2 * n - 1]) (i % 2 == 0 ? 1 : 0.5) * [cos(i * 180 / n), sin(i * 180 / n)]]);
}
