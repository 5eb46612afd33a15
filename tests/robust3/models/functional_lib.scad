// Library-style code: function literals, higher-order functions, let/assert/echo, list
// comprehensions with each/if/else, children() with indices and $children.
map = function(f, v) [for (x = v) f(x)];
filter = function(p, v) [for (x = v) if (p(x)) x];
fold = function(f, acc, v, i = 0) i >= len(v) ? acc : fold(f, f(acc, v[i]), v, i + 1);
sq = function(x) x * x;
heights = map(function(x) 2 + x / 2, [for (i = [0 : 5]) i * i]);
evens = filter(function(x) x % 2 == 0, [0 : 9]);
total = fold(function(a, b) a + b, 0, heights);
assert(total > 0, "heights must be positive");
echo(heights = heights, evens = evens, total = total, sq3 = sq(3));
flat = [for (row = [[1, 2], [3]]) each row];
echo(flat = flat, tag = [for (x = flat) x > 1 ? "big" : "small"]);

module spread(step = 10) {
  echo(n = $children);
  for (i = [0 : $children - 1]) translate([i * step, 0, 0]) children(i);
}
module pillar(h) let(r = h / 4) cylinder(r = r, h = h, $fn = 12);

spread(12) {
  for (h = heights) if (h < 6) pillar(h);
  cube(5);
  let(s = sqrt(16)) sphere(s, $fn = 16);
  pillar(heights[len(heights) - 1] / 3);
}
