echo([for (i = 0; i < 5; i = i + 1) i]);
echo([for (a = 0, b = 1; a < 50; a = b, b = a + b) a]);
echo([for (i = 10; i > 0; i = i - 3) i]);
