// Customizer-style parameters overridden on the command line (the test passes
// -D 'size=[30,20,10]' -D 'label="OK"' -D holes=3): a box with a row of holes and an echo.
size = [10, 10, 10];
label = "default";
holes = 1;
echo(size = size, label = label, holes = holes);
difference() {
  cube(size);
  for (i = [1 : holes]) translate([i * size[0] / (holes + 1), size[1] / 2, -1]) cylinder(r = 2, h = size[2] + 2, $fn = 8);
}
