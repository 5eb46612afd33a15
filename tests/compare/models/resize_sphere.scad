resize([10,4,6]) sphere(1, $fn=20);
