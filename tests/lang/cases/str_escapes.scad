echo("tab\there", "bs\\", "q\"q", ord("\n"), ord("\r"), ord("\t"));
echo(str("a\tb"), len("a\tb"), len("\\"), len("\""), len("a\nb\r"));
