s = "héllo wörld";
echo(len(s), s[0], s[1], s[2], s[7], s[10], s[11]);
echo([for (c = "añb") c]);
