module show() echo($q);
let($q = "from let") show();
echo(let($q = 2) $q);
