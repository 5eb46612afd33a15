render() group() { cube(3); translate([0,0,3]) cylinder(h=2, r=1.5, $fn=10); }
