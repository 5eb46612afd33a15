// A module that instantiates itself without end.
module m(n) { m(n + 1); }
m(0);
