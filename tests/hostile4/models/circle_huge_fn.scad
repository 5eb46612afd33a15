circle(10, $fn=1e9);
