a = [1, 2];
assert(len(a) == 3);
