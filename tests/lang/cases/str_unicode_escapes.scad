echo("\u00e9", "\u20ac", "\U01F600", len("\u20ac"), len("\U01F600"));
echo(ord("\u20ac"), ord("\U01F600"));
