function check(x) = x < 0;
v = [3];
assert(check(v[0]) || -v[0] > [1, 2][1] && "s" == "t");
