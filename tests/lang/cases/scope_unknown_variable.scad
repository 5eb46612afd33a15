echo(q);
z = q + 1;
echo(z);
