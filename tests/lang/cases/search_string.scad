echo(search("a", "abcabc"), search("abc", "abcabc"), search("abc", "abcabc", 0), search("xa", "abcabc"));
echo(search("ab", "abab", 2), search("", "abc"), search("a", ""));
