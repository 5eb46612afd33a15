echo([for (i = [0:0.3:1]) i], [for (i = [-0:1]) i], [for (i = [0.5:2]) i]);
