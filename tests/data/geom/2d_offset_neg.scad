offset(r=-0.5, $fn=12) circle(2, $fn=12);
