// projection() of a 5e5-vertex sphere: every face in one Clipper union took 26 s at $fn=500
// (2.5e5 faces) and over 100 s at $fn=1414; the faces' edges with opposite pairs cancelled: 1 s.
linear_extrude(1) projection() sphere(10, $fn=1000);
