echo("a" < "b", "abc" < "abd", "ab" < "abc", "B" < "a", "a" == "a", "a" != "b");
echo("a" <= "a", "b" >= "a", "" < "a", "é" > "z");
