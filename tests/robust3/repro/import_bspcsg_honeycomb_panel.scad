// Kernel bug (mesh import): a closed, oriented 2-manifold OFF file (meshcheck.py: no problems)
// unioned with a distant unit cube, which coarsens the grid. Expected volume: file + 1.
union() {
  import("files/bspcsg_honeycomb_panel.off");
  translate([0, 0, -100]) cube(1);
}
