// Convex hull of 200 seeded random points as tiny cubes.
pts = [for (i = [0 : 199]) rands(-10, 10, 3, i)];
hull() for (p = pts) translate(p) cube(0.1, center = true);
