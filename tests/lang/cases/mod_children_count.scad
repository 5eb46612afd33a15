module count() echo($children);
count();
count() cube();
count() { cube(); sphere(); }
count() { cube(); if (false) sphere(); for (i = [1:3]) cube(); }
