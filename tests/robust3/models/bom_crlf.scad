// BOM and CRLF line endings (Windows editors)
size = 10;
/* block
 comment */
cube([size, size, 5]);
translate([0, 0, 5])
  cylinder(r = 3, h = 4, $fn = 12);
