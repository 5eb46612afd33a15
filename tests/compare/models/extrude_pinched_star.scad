// A pentagram: Clipper's even-odd result runs each outline through the inner corners twice
// (the outline touches itself). The caps' ear clipping used to fold a pair of triangles over
// the gap between two points, and the solid gained 3e-4 of its volume.
star = [for (i = [0:4]) 15 * [cos(i * 144), sin(i * 144)]];
linear_extrude(2) polygon(star);
