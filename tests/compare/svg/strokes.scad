// SVG strokes: widths, caps, joins, a stroke scaled by its group (strokes.svg).
linear_extrude(1) import("strokes.svg");
