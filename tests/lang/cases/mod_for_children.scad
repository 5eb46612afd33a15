module each_child() for (i = [0:$children - 1]) { echo(i); children(i); }
each_child() { echo("a"); echo("b"); echo("c"); }
