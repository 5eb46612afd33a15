f = function(x) x;
echo(is_undef(undef), is_undef(0), is_undef(nosuchvar), is_num(1), is_num(0/0), is_num(1/0), is_num("1"));
echo(is_bool(true), is_bool(0), is_string(""), is_string(["a"]), is_list([]), is_list("ab"), is_list([0:1]));
echo(is_function(f), is_function(1), is_function(undef), is_list(undef), is_num(true));
