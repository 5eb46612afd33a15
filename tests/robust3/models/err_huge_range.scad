// A 1e7-element range materialised into a list and then into geometry.
v = [for (i = [0 : 1e7]) i];
echo(len(v));
for (i = [0 : 1e7]) translate([i, 0, 0]) cube(0.5);
