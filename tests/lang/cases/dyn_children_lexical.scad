module outer() { echo("outer", $children); inner() { echo("child of inner", $children); } }
module inner() children();
outer() { cube(); cube(); }
