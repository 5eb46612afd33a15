circle(1, $fn=5);
