s = "hello";
echo(s[0], s[4], s[5], s[-1], s[1.7], s[-0.5], s[undef], s["a"]);
echo(s.x, s.y, s.z);
