echo([for (i = [0:-1:3]) i]);
echo([for (i = [3:1:0]) i]);
