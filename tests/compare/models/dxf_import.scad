// DXF: import() of every layer (LINE rectangle, two CIRCLEs = a ring by even-odd, ARC + LINE,
// closed LWPOLYLINE, ELLIPSE), the deprecated linear_extrude(file=)/rotate_extrude(file=) forms,
// a layer with origin and scale, and $fn for the circles.
linear_extrude(2) import("dxf_shapes.dxf");
translate([0, 20, 0]) linear_extrude(file = "dxf_shapes.dxf", layer = "lw", height = 3);
translate([0, 60, 0]) rotate_extrude(file = "dxf_shapes.dxf", layer = "lw", origin = [38, 0], $fn = 24);
translate([0, -20, 0]) linear_extrude(1)
  import("dxf_shapes.dxf", layer = "circles", origin = [20, 3], scale = 1.5, $fn = 17);
