// A search term that is not a number, string or vector (undef, a bool, a range, a function)
// gives undef without a warning.
f = function(x) x;
echo(search(undef, [1, 2]), search(undef, [1, undef]), search(true, [1, true]), search(true, "abc"));
echo(search([1:2], [1, 2, 3]), search(f, [1]), search(undef, undef), search([undef], [1, undef]), search(1.5, [1.5]));
