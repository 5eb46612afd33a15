echo(PI, 2 * PI, PI / 2, -PI);
echo(str(PI));
