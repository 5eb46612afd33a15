echo([for (i = [0:5]) if (i % 2 == 0) if (i > 2) "big-even" else "small-even"]);
