// A rounded offset of a 10000-spike star with $fn=1e5: Clipper was asked for ~5e8 points
// (4.2 GB, then std::bad_alloc).
n = 10000;
offset(r=1, $fn=1e5)
  polygon([for (i = [0:2 * n - 1]) (i % 2 == 0 ? 10 : 1) * [cos(i * 180 / n), sin(i * 180 / n)]]);
