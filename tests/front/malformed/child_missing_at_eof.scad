// expect: 3:1: error: expected ';' before end of file
translate([1, 0, 0]) cube()
