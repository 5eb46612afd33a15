echo([for (i = [5:5]) i], [for (i = [5:1:5]) i], [for (i = [5:-1:5]) i]);
