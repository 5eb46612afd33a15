echo(true + true, true * 2, true + 1, -false);
