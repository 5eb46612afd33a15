echo(sin(1/0), cos(0/0), tan(-1/0), asin(0/0), atan(-1/0), atan2(1/0, 1/0));
