// surface(): an RGB PNG (luma 0.2126 R + 0.7152 G + 0.0722 B scaled to 0..100), plain and
// inverted (OpenSCAD 2021.01's 100/255 * (1 - luma)), scaled down.
scale([1, 1, 0.05]) surface("surface_rgb.png");
translate([0, 8, 0]) scale([1, 1, 0.01]) surface("surface_rgb.png", invert = true, center = true);
