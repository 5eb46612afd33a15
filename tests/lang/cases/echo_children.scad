echo("outer") echo("inner") echo("innermost");
