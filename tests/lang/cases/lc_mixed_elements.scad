echo([0, for (i = [1:2]) i, 10, if (true) 20, if (false) 30]);
