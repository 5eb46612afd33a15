for (v = [0, 1, "", "a", [], [0], undef, 0/0]) if (v) echo("true", v); else echo("false", v);
