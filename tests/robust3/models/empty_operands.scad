// Empty operands, as OpenSCAD 2021.01 folds them: an intersection with an empty operand is
// empty, and so is a difference whose first operand is. An empty group counts as one (a for()
// over nothing, a module or let() that made nothing, an if() whose branch made nothing; an
// if (false) without else is no operand), and so does a child of the other dimension.
holes = [];
module pegs(list) for (p = list) translate(p) cylinder(r = 1, h = 5, $fn = 16);
module nothing() {}
difference() { cube([20, 10, 2]); pegs(holes); }                   // kept: subtracts nothing
translate([0, 15, 0]) difference() { pegs(holes); cube(5); }        // empty
translate([0, 30, 0]) intersection() { cube(10); nothing(); }       // empty
translate([0, 45, 0]) intersection() { cube(10); if (len(holes) == 0) { } }  // empty
translate([15, 30, 0]) intersection() { cube(4); if (len(holes) > 0) pegs(holes); }  // kept
translate([30, 30, 0]) intersection() { cube(10); square(5); }      // empty (2D ignored)
translate([30, 0, 0]) linear_extrude(2)
  intersection() { square(8); for (p = holes) translate(p) circle(1); }  // empty
translate([45, 0, 0]) linear_extrude(2)
  intersection() { square(7); translate([2, 2]) circle(3, $fn = 20); }  // kept
translate([60, 0, 0]) intersection() { cube(6); let(k = 1) { } }  // empty
