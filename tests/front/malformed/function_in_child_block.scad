// expect: 3:3: error: function definitions are not allowed inside a module instantiation
for (i = [1:2]) {
  function f() = 1;
  cube(i);
}
