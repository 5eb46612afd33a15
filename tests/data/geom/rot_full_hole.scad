rotate_extrude($fn=8) difference() { translate([3,0]) square(2, center=true); translate([3,0]) square(1, center=true); }
