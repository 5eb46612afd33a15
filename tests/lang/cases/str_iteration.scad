for (c = "xyz") echo(c);
echo([for (c = "") c]);
echo([each "abc"]);
