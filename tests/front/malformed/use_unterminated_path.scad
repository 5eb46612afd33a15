// expect: 2:5: error: unterminated path: expected '>'
use <abc
cube();
