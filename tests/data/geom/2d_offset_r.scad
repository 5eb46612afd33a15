offset(r=1, $fn=8) square(2);
