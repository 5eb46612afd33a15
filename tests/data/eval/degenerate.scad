module e() {} e();
translate([1,0,0]);
union();
translate([1,2]) { }
for (i=[]) cube();
#translate([1,0,0]) cube();
group() { %cube(); sphere(); }
cube([1,2]);
cylinder(10,5);
cube(-1);
scale([1,2]) cube();
circle(d=4);
color("#ff000080") cube();
color("red", 0.5) cube();
color() cube();
linear_extrude(10) circle();
rotate([0,0,0]) cube(); rotate(a=30, v=[1,1,0]) cube();
mirror() cube();
