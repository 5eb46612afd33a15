// resize() with auto, color(), render() and % / * modifiers (ignored / removed).
resize([20, 0, 0], auto = true) sphere(5, $fn = 20);
translate([30, 0, 0]) color("red", 0.5) render() difference() { cube(10); sphere(6, $fn = 16); }
%translate([0, 30, 0]) cube(50);
*translate([0, 30, 0]) cube(50);
translate([0, -20, 0]) resize([10, 5, 2]) cube(1);
