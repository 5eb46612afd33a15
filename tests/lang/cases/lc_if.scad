echo([for (i = [1:10]) if (i % 3 == 0) i]);
echo([for (i = [1:5]) if (i > 10) i]);
