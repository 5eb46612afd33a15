// Statements that make a group without geometry (they empty an intersection() they are an
// operand of): a taken if() branch, even empty or making only an echo, let(), for() over
// nothing, union() {}, a module that makes nothing. An if (false) without else makes nothing.
if (true) { }
if (false) cube(1);
if (false) cube(1); else { }
if (true) echo("x");
for (i = []) cube(1);
union() { }
module e() { }
e();
let(a = 1) { }
intersection() { cube(2); if (true) { } }
