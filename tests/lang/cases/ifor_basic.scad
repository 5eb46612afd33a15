intersection_for (i = [1:3]) echo("ifor", i);
intersection_for (i = [0:1], j = [5, 6]) echo(i, j);
