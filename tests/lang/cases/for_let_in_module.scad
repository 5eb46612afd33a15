for (i = [1:2]) let(j = i * 2) echo(i, j);
