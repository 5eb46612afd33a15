// expect: 2:20: error: an assignment cannot be a single child statement (put it in { })
translate([1,0,0]) a = 1;
cube();
