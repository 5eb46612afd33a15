// Definitions are not allowed in a call's child block.
translate([1, 0, 0]) function f() = 1;
