module show() echo($i);
for ($i = [1:2]) show();
