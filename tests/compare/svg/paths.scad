// SVG path data: every command (tests/compare/svg/paths.svg).
linear_extrude(1) import("paths.svg");
