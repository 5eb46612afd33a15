// Two functions calling each other without end.
function a(n) = 1 + b(n);
function b(n) = 1 + a(n);
echo(a(0));
