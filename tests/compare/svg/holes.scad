// SVG fill: even-odd per element, union across elements (holes.svg).
linear_extrude(1) import("holes.svg");
