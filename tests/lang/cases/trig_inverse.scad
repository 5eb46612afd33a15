echo(asin(0), asin(0.5), asin(1), asin(-1), asin(2), asin(sqrt(2) / 2), asin(sqrt(3) / 2));
echo(acos(1), acos(0.5), acos(0), acos(-1), acos(-0.5), acos(1.1));
echo(atan(1), atan(-1), atan(0), atan(1 / 0), atan(sqrt(3)), atan(1 / sqrt(3)));
