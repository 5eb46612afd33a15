// args: -D s="two words" -D t="x\ty"
echo(s, len(s), t, len(t));
