echo(let(a = 1, b = a + 1, a = 10) [a, b]);
