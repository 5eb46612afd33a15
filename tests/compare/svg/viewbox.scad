// SVG viewBox + preserveAspectRatio, centred on the origin (viewbox.svg).
linear_extrude(1) import("viewbox.svg", center = true);
