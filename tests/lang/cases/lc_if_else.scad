echo([for (i = [1:6]) if (i % 2 == 0) "even" else "odd"]);
echo([for (i = [1:6]) if (i < 3) i else if (i < 5) -i else 0]);
