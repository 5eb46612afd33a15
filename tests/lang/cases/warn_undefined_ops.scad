echo([1] + 1, "a" - 1, true * false, [1, 2] / [1]);
