// 10^4 unioned cubes, well within kMaxModelVertices: 0.6 s.
for (i = [0:99], j = [0:99]) translate([i * 2, j * 2, 0]) cube(1);
