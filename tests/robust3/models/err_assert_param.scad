// A library-style parameter check failing with assert().
module box(size) {
  assert(size > 0, str("box: size must be positive, got ", size));
  cube(size);
}
box(3);
box(-2);
