// Name tag: embossed text on a rounded plate, engraved text on the back.
$fn = 24;
difference() {
  union() {
    hull() for (x = [5, 65]) translate([x, 5, 0]) cylinder(r = 5, h = 2);
    translate([6, 2, 2]) linear_extrude(1.5) text("Hello 3D", size = 7, font = "DejaVu Sans:style=Bold");
  }
  translate([35, 5, -0.01]) mirror([1, 0, 0]) linear_extrude(0.6)
    text("bspcsg", size = 4, font = "DejaVu Sans Mono", halign = "center", valign = "center");
}
