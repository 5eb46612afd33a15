echo(is_num(), is_undef(1, 2), is_list());
