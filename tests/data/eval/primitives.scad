module m() { cube(); sphere(2); }
m();
for (i=[0:1]) translate([i,0,0]) cube(1);
if (true) cylinder(h=2, r=1, $fn=8);
union() { circle(5); square([2,3], center=true); }
color("red") cube();
color([0.5,0.5,0.5,0.5]) cube();
rotate([10,20,30]) cube();
rotate(45) cube();
scale(2) cube();
mirror([1,1,0]) cube();
difference() { cube(); cylinder(r1=1, r2=2, h=3); }
linear_extrude(height=5, twist=30, scale=[1,2]) square();
rotate_extrude(angle=90) translate([2,0]) circle(1);
polyhedron(points=[[0,0,0],[1,0,0],[0,1,0],[0,0,1]], faces=[[0,1,2],[0,1,3],[0,2,3],[1,2,3]]);
polygon(points=[[0,0],[1,0],[0,1]]);
polygon([[0,0],[1,0],[0,1],[0.1,0.1],[0.5,0.1],[0.1,0.5]], [[0,1,2],[3,4,5]]);
hull() { cube(); sphere(); }
minkowski() { cube(); sphere(); }
offset(r=1) square();
offset(delta=1, chamfer=true) square();
projection(cut=true) cube();
render() cube();
resize([2,2,2]) cube();
multmatrix([[1,0,0,1],[0,1,0,2],[0,0,1,3]]) cube();
#cube();
%cube();
intersection_for(i=[0:1]) cube(i+1);
intersection() { cube(); sphere(); }
group() cube();
let(a=1) cube(a);
echo("x") cube();
assert(true) cube();
children();
sphere(d=3, $fa=5, $fs=0.1);
