echo([for (i = [0:0.1:0.3]) i]);
echo(len([for (i = [0:0.1:1]) i]));
echo([for (i = [0:1/3:1]) i]);
