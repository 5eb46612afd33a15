// Parameter defaults: plain names resolve in the defining scope (an earlier parameter is not
// visible), special variables dynamically: through the earlier $-parameters' defaults, then
// the caller's chain. Arguments of the same call ($fn = 4) are bound after the defaults.
function dflt(a = $fn * 2) = a;
echo(dflt(), let($fn = 9) dflt(), dflt($fn = 4));
module m(a = $fn) echo(a);
m();
m($fn = 5);
let($fn = 6) m();
module outer() m();
outer($fn = 8);
x = 3;
function g(a = x) = a;
function h() = let(x = 10) g();
echo(g(), h());
function p($q = 2, a = $q * 10) = a;
echo(p(), p($q = 3), p(3));
$r = 1;
function rr(a = $r) = a;
module caller() { $r = 7; echo(rr()); }
caller();
function segs2(r) = $fn > 0 ? $fn : 5;
function cyl_pts(r = 1, n = segs2(1)) = n;
echo(cyl_pts(), let($fn = 12) cyl_pts(), cyl_pts(n = 3));
function lit(f = function(x) x * $fn) = f(2);
echo(lit(), let($fn = 3) lit());
function k(a = 1, b = a * 10) = b;
echo(k(5, 7), k(b = 3));
