// args: -D n=4
function sq(k) = k * k;
echo(sq(n));
