echo(atan2(1, 1), atan2(1, 0), atan2(0, -1), atan2(-1, 0), atan2(-1, -1), atan2(0, 0), atan2(0, 1));
echo(atan2(sqrt(3), 1), atan2(1, sqrt(3)), atan2(3, 4), atan2(-0, -1));
