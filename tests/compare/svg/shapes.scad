// SVG basic shapes and transforms; defs and text not drawn (shapes.svg).
linear_extrude(2) import("shapes.svg");
