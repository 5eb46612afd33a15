echo([for (i = [1:3]) assert(i < 5) i]);
