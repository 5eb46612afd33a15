module p() echo($v);
module q() { $v = 2; p(); }
$v = 1;
p();
q();
p($v = 3);
