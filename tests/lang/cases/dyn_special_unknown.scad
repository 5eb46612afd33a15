echo($nosuch);
echo(is_undef($nosuch));
