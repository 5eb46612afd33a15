// Spiral ramp: polyhedron built from a rectangle swept along a helix (closed end caps), its
// faces wound the wrong way round (counter-clockwise seen from outside), as hand-written
// polyhedra often are; OpenSCAD still reads it as the solid it encloses.
seg = 60; turns = 1.5; R = 12; w = 3; t = 1.2; rise = 6;
n = floor(seg * turns);
function P(i, k) = let(a = i * 360 / seg, r = R + (k % 2) * w, z = i * rise / seg + (k >= 2 ? t : 0))
  [r * cos(a), r * sin(a), z];
pts = [for (i = [0 : n]) for (k = [0, 1, 3, 2]) P(i, k)];
faces = concat(
  [for (i = [0 : n - 1]) for (k = [0 : 3])
     let(a = i * 4 + k, b = (i + 1) * 4 + k, c = (i + 1) * 4 + (k + 1) % 4, d = i * 4 + (k + 1) % 4)
     each [[a, b, c], [a, c, d]]],
  [[0, 1, 2, 3], [n * 4 + 3, n * 4 + 2, n * 4 + 1, n * 4]]);
polyhedron(points = pts, faces = faces);
cylinder(r = R + 0.5, h = rise * turns + t, $fn = seg);
