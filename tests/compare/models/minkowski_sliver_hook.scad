// Minkowski sum of a drilled block whose flat faces carry sliver triangles a grid step wide
// next to the hole's corners (a boolean's output: its faces were split by planes passing a grid
// step from the hole) and a small sphere. A convex patch grown across such a sliver turned back
// on itself and went on around the hole; its hull filled part of the hole (+8e-4 volume).
minkowski() {
  import("minkowski_sliver_hook_block.off");
  sphere(0.5, $fn = 8);
}
