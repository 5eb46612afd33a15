// 10^6 unioned cubes (8e6 vertices): 99856 took 9.9 s and 1.3 GB, so this would need ~13 GB.
for (i = [0:999], j = [0:999]) translate([i * 2, j * 2, 0]) cube(1);
