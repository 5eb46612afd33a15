module m() children(); m();
module m2() { children(); children(0); } m2() echo("x");
cube() sphere();
union() { cube(); circle(); }
sphere(r=2, d=2);
cylinder(r=1, r1=2);
square([1,2,3]);
circle(r="a");
cube(size=2, foo=3);
$fa = 0.001; sphere(1);
linear_extrude(height=2) { square(); square([2,1]); }
