echo(ord("A"), ord("AB"), ord("é"), ord("€"), ord(""));
echo(ord(65));
echo(ord(["A"]));
