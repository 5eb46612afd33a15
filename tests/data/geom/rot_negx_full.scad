rotate_extrude($fn=6) translate([-3,0]) square([1,1]);
