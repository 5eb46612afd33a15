a = 2;
b = 8;
echo([a:b], [a * 2:a:b + 2], [for (i = [a:a:b]) i * i]);
