// import() of a binary STL whose 80-byte header starts with "solid" (the classic ASCII/binary
// detection trap) and of an OFF with quad faces, comments and CRLF line endings.
difference() {
  import("lib/box_binary.stl");
  translate([5, 10, -1]) cylinder(r = 3, h = 10, $fn = 12);
}
translate([20, 0, 0]) scale([1, 1, 2]) import("lib/box_quads_crlf.off");
