// A call in tail position (the whole body, or after let/assert/echo) still sees the caller's
// special variables dynamically: the parameters and let bindings of the frames it replaces.
function a($x) = b();
function b() = $x;
function c($x) = let(y = 1) b();
function d(n, $acc) = n == 0 ? $acc : d(n - 1, $acc = $acc + n);
function e(n) = n == 0 ? $m : let($m = n) e(n - 1);
function f($fn) = g(1);
function g(r) = $fn > 0 ? $fn : 5;
echo(a(5), c(6), d(100, $acc = 0), e(5), f(12), g(1));
function lvar() = let($z = 3) zz();
function zz() = $z;
echo(lvar(), let($z = 4) zz());
function deep(n, $k) = n == 0 ? $k : deep(n - 1);
function deep2(n) = n == 0 ? $k : deep2(n - 1);
echo(deep(1000, $k = 7), let($k = 8) deep2(1000));
h = function($w) function() $w;
function call0(fn) = fn();
echo(call0(h(9)), let($w = 2) call0(function() $w));
