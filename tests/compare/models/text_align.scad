// text(): halign/valign/spacing/$fn, a font style, and a boolean with a 3D solid.
difference() {
  cube([30, 14, 3], center = true);
  translate([0, 0, -1]) linear_extrude(5)
    text("b8", size = 8, font = "DejaVu Serif:style=Bold", halign = "center", valign = "center",
         spacing = 1.1, $fn = 24);
}
