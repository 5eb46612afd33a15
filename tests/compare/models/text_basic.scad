// text(): default font (fontconfig's match for "Liberation Sans"), size 10, extruded; and a
// bold style (OpenSCAD writes 6 digits, so thin strokes are kept few to stay within 1e-5).
linear_extrude(2) text("A");
translate([0, -15, 0]) linear_extrude(2) text("g5", font = "DejaVu Sans:style=Bold");
