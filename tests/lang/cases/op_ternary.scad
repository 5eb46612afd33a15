x = 5;
echo(x > 3 ? "big" : "small", x < 3 ? "big" : x == 5 ? "five" : "other");
echo(true ? 1 : 0 + 10, (false ? 1 : 0) + 10);
