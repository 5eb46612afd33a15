// Huge $fn on a sphere: OpenSCAD would try 1e9 fragments.
sphere(10, $fn = 1e9);
