// Metric-style thread built as one polyhedron helix (a ring of quads per turn step),
// the way thread libraries without linear_extrude twist do it. Faces are triangles, so the
// solid does not depend on how a non-planar quad is split.
pitch = 2;
turns = 3;
r_minor = 4;
depth = 1.1;
seg = 24;

function thread_pt(i, k) =
  let(a = i * 360 / seg, z = i * pitch / seg,
      prof = [[r_minor, 0], [r_minor + depth, pitch * 0.25], [r_minor + depth, pitch * 0.35], [r_minor, pitch * 0.6]][k])
  [prof[0] * cos(a), prof[0] * sin(a), z + prof[1]];

n = turns * seg;
points = [for (i = [0 : n]) for (k = [0 : 3]) thread_pt(i, k)];
faces = concat(
  [for (i = [0 : n - 1]) for (k = [0 : 3])
     let(a = i * 4 + k, b = i * 4 + (k + 1) % 4, c = (i + 1) * 4 + (k + 1) % 4, d = (i + 1) * 4 + k)
     each [[a, b, c], [a, c, d]]],
  [[3, 2, 1, 0]],
  [[n * 4, n * 4 + 1, n * 4 + 2, n * 4 + 3]]);

union() {
  polyhedron(points, faces);
  translate([0, 0, -1]) cylinder(r = r_minor + 0.05, h = turns * pitch + 2, $fn = seg);
}
