function boom() = echo("evaluated") true;
echo(false && boom());
echo(true || boom());
echo(true && boom());
