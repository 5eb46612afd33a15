// SVG: stroked curves (strokes_curved.svg).
linear_extrude(1) import("strokes_curved.svg");
