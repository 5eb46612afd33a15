// OpenSCAD's own output of recursive_tree.scad read back onto a coarser grid (a far cube): the
// result touches itself along two edges whose end vertices each had one fan, so splitting
// vertices could not separate the sheets (2 non-manifold edges). The kernel now pairs such an
// edge's faces across the other wedges. Expected: closed 2-manifold, volume file + 1.
union() {
  import("../repro/files/openscad_recursive_tree.off");
  translate([0, 0, -100]) cube(1);
}
