// SVG px and in units at dpi = 96 (units.svg).
linear_extrude(1) import("units.svg", dpi = 96);
