a = 1;
b = [1, 2];
assert(a > 0 && len(b) == 2 || !is_undef(a), "first passes");
assert(b[0] + a * 2 >= 10 ? true : a == 7, str("value ", a));
