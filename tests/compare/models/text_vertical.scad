// text(): top-to-bottom direction, centred, rotated into 3D by rotate_extrude-free means.
rotate([90, 0, 0]) linear_extrude(1, center = true)
  text("OK", size = 5, direction = "ttb", halign = "center", valign = "center");
