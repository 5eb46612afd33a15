echo([each [3:1]]);
