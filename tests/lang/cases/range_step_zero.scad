echo([for (i = [0:0:3]) i]);
echo([0:0:3]);
