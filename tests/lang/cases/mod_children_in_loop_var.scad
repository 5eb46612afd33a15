module rep(n) for (i = [1:n]) children();
rep(2) echo("child");
