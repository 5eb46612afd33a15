echo([undef, true, false, [], "", [[]], [0:0], 0/0, -1/0]);
echo(str([undef, true, "", [0:0]]));
