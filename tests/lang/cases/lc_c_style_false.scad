echo([for (i = 0; i < 0; i = i + 1) i]);
echo([for (i = 0; false; i = i + 1) i]);
