// An Inkscape-style drawing (inkscape.svg): the usual namespaces and layers.
linear_extrude(3) import("inkscape.svg");
