// hull() of a polyhedron's 10^6 points, a 100 x 100 x 100 lattice (every point in some face, as
// only those count): maximally coplanar input for the exact Quickhull; the hull is the cube.
// (10^6 points on a sphere, all of them hull vertices: 17 s, 1.5 GB.)
pts = [for (x = [0:99]) for (y = [0:99]) for (z = [0:99]) [x, y, z]];
hull() polyhedron(pts, [for (k = [0:999]) for (j = [0:999]) let(i = k * 1000 + j)
                          [i, (i + 1) % 1000000, (i + 2) % 1000000]]);
