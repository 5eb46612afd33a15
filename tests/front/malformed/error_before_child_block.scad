// expect: 3:18: error: expected expression before ')'
// expect: 5:9: error: expected expression before ')'
translate([1, 2, ) { cube(); }
sphere();
echo(1 +);
