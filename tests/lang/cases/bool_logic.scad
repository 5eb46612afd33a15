echo(true && false, true || false, false || false, true && true);
echo(1 && 2, 0 || "", [] || [1], "a" && 0);
