square([2,3], center=true);
