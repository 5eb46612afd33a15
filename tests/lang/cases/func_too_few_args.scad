function f(a, b) = is_undef(b) ? "b undef" : a + b;
echo(f(1), f(), f(1, 2));
