x = 1;
function = 3;
