// text() layout: italic serif with halign/valign/spacing, top-to-bottom, empty, right-to-left.
$fn = 12;
linear_extrude(1) text("Ab", size = 5, font = "DejaVu Serif:style=Italic", halign = "right", valign = "top", spacing = 1.3);
translate([0, -20, 0]) linear_extrude(1) text("VT", size = 4, direction = "ttb", font = "DejaVu Sans");
translate([20, -20, 0]) linear_extrude(1) text("", size = 4);
translate([20, 0, 0]) linear_extrude(1) text("a b", size = 4, direction = "rtl", font = "DejaVu Sans Mono");
