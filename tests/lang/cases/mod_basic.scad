module greet(name = "world") echo(str("hello ", name));
greet();
greet("you");
greet(name = "named");
