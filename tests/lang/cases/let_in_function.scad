function area(w, h) = let(a = w * h, p = 2 * (w + h)) [a, p];
echo(area(3, 4));
