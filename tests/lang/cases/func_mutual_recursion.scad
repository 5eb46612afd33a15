function is_even(n) = n == 0 ? true : is_odd(n - 1);
function is_odd(n) = n == 0 ? false : is_even(n - 1);
echo(is_even(10), is_odd(7), is_even(7));
