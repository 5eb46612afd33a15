mirror([1,0]) circle(1, $fn=5);
