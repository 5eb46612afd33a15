$s = 1;
module show() echo($s);
let($s = 2) show();
show();
