rotate_extrude($fn=5) square([1,1]);
