s = "ab
cd";
echo(s, len(s));
