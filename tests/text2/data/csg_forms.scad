// Every text/surface/DXF/SVG form whose .csg line tests/text2/csg_vs_openscad.sh compares with
// OpenSCAD 2021.01's own `-o x.csg` (timestamps set to 0 on both sides).
text("A");
text("Hello", size=5.5, font="DejaVu Serif:style=Bold", halign="center", valign="top", spacing=1.2, $fn=20);
text(12);
text("ab", 3, "DejaVu Sans Mono", script="latin", direction="btt", language="de");
text("a", $fn=7, $fa=0.5, $fs=0.25, size=1/3);
text("مرحبا");
text("日本", valign="center");
text("");
translate([0, 20]) text("x", spacing=0.5, direction="rtl");
surface("heights.dat", center=true, convexity=5);
surface(file="surface_rgb.png", invert=true);
import("dxf_shapes.dxf", layer="lw");
import(file="dxf_shapes.dxf", scale=2, origin=[3,4], $fn=10);
linear_extrude(height=3, file="dxf_shapes.dxf", layer="circles");
linear_extrude(height=3, twist=30, slices=4, file="dxf_shapes.dxf", origin=[1,2]);
rotate_extrude(file="dxf_shapes.dxf", layer="lw", angle=90);
import("svg_small.svg");
import(file="svg_small.svg", center=true, dpi=96, $fn=7);
import("svg_small.svg", dpi=25.4, convexity=3);
