echo([echo("x") 1, echo("y") 2, echo("z") 3]);
