s = "Hello, wörld €";
codes = [for (c = s) ord(c)];
echo(codes, chr(codes) == s, len(chr(codes)));
