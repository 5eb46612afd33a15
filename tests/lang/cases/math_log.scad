echo(log(100), log(1000), log(2, 8), log(10, 0.001), log(1), log(0), log(2, 1024));
echo(log(), log(1, 2, 3), log("x"));
