// expect: 3:3: error: unterminated comment
cube();
  /* a comment
that never ends
