echo([for (i = [1:5]) i * i]);
echo([for (x = [1, 2, 3]) [x, x * 2]]);
echo([for (c = "ab") str(c, c)]);
