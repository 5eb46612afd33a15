cube(1);
frobnicate(size = 3);
  indented_unknown();
