translate([1, 0, 0]) rotate(45) echo("inside transform");
union() { echo("u1"); echo("u2"); }
difference() { echo("d1"); echo("d2"); }
