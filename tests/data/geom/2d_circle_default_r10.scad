circle(10);
