// OpenSCAD 2021.01 evaluates assert's message even when the condition holds (its echo and
// warnings appear), resolves the arguments like a call (too many, unknown, duplicate), and
// never evaluates an argument that binds to no parameter.
function f(x, t) = echo(t) x;
a = assert(f(true, "x1"), f("m", "x2"), f(3, "x3")) 1;
b = assert(message = f("m", "n1"), condition = f(true, "n2")) 1;
c = assert(f(true, "u1"), foo = f(1, "u2")) 1;
d = assert(f(true, "w1"), f("m", "w2"), message = f("mm", "w3")) 1;
e = assert(true, [1] + "x") 2;
g = assert(true, undef) 3;
echo(a, b, c, d, e, g);
assert(f(true, "s1"), f("msg", "s2"));
assert(true, [1] + "y");
assert(f(true, "t1"), f("msg", "t2"), f(3, "t3"));
assert(false, undef);
