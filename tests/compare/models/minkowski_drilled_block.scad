// Minkowski sum of a non-convex solid (a block with a through hole, whose flat faces are cut
// into many triangles) and a small sphere: pieces are hulls of convex planar patches.
minkowski() {
  difference() {
    cube([12, 8, 4], center = true);
    cylinder(h = 10, r = 2, center = true, $fn = 12);
  }
  sphere(0.5, $fn = 8);
}
