// OpenSCAD 2021.01 runs a function's tail call of itself in a loop that resolves the call
// site once: its warnings come the first time only, and the defaults of the parameters the
// site does not bind are evaluated then and reused by every later pass through that site,
// from any call. Calls of other functions (u, v) evaluate their defaults every time.
function a(n, x = echo("a default") 1) = n == 0 ? x : a(n - 1);
echo(a(1));
echo(a(3));
function b(n, x = echo("b default") 1) = n == 0 ? x : b(n - 1, x);
echo(b(3));
function d(n, x = echo("d default") 1) = n == 0 ? x : n > 2 ? d(n - 1) : d(n - 1, 5);
echo(d(4));
function c(n, x = echo("c default") 1) = n == 0 ? x : n % 2 ? c(n - 1) : let(m = n - 1) c(m);
echo(c(3));
function g(n, x = echo("g x") 1, y = echo("g y") 2) = n == 0 ? [x, y] : g(n - 1, y = 3);
echo(g(3));
function u(n, x = echo("u default") 1) = n == 0 ? x : v(n - 1);
function v(n, y = echo("v default") 2) = n == 0 ? y : u(n - 1);
echo(u(3, 7));
function s(n, x = $v) = n == 0 ? x : s(n - 1);
echo(let($v = 1) s(1), let($v = 2) s(1), let($v = 3) s(0));
function t(n, acc = 0, extra = 100) = n == 0 ? [acc, extra] : t(n - 1, acc + 1);
echo(t(2, 0, 5));
function h(n, x = echo("h default") 1) = n == 0 ? x : h(n - 1, q = echo("h q") 2);
echo(h(2));
echo(h(1));
function w(n, acc = 0) = n == 0 ? acc : w(n - 1, acc + 1, 99);
echo(w(3, 0));
lit = function(n, x = echo("literal default") 1) n == 0 ? x : lit(n - 1);
echo(lit(3));
