echo([each [1:3]], [0, each [1:2:7], 9]);
