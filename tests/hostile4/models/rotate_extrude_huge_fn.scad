rotate_extrude($fn=1e6) translate([5, 0]) square(1);
