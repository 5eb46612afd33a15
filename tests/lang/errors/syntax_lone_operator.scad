echo(1);
*;
+;
