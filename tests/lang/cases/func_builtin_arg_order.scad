// Builtin functions evaluate their arguments first to last (user functions and modules last
// to first): the order shows in echo() side effects and in unseeded rands() after a seeded one.
function f(x, t) = echo(t) x;
function g(a, b) = [a, b];
a1 = concat(f([1], "concat1"), f([2], "concat2"), f([3], "concat3"));
a2 = max(f(1, "max1"), f(2, "max2"));
a3 = str(f(1, "str1"), b = f(2, "str2"), f(3, "str3"));
a4 = rands(f(0, "rands1"), f(1, "rands2"), f(2, "rands3"), f(4, "rands4"));
a5 = search(f(1, "search1"), f([1, 2], "search2"), f(0, "search3"));
a6 = lookup(f(1, "lookup1"), f([[0, 0], [2, 2]], "lookup2"));
a7 = g(f(1, "g1"), f(2, "g2"));
function r(n) = rands(0, 1, n);
function sh(list, seed) =
  len(list) <= 1 ? list :
  let(rval = is_num(seed) ? rands(0, 1, len(list), seed) : r(len(list)),
      left = [for (i = [0:len(list) - 1]) if (rval[i] < 0.5) list[i]],
      right = [for (i = [0:len(list) - 1]) if (rval[i] >= 0.5) list[i]])
  concat(sh(left), sh(right));
echo(sh([1, 2, 3, 4, 5, 6, 7, 8, 9, 10], 3));
echo(concat(rands(0, 10, 2, 7), rands(0, 10, 2)), [rands(0, 10, 1, 7), rands(0, 10, 1)]);
