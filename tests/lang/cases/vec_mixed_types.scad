echo([1, "a", true, undef, [2], [0:1:2], 1/0]);
