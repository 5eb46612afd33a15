echo(later(2));
function later(x) = x * helper;
helper = 7;
