echo(len([for (i = [0:999999]) i]));
echo(len([for (i = [0:1000000]) i]));
