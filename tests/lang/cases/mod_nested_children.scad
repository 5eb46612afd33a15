module outer() inner() children();
module inner() { echo("inner", $children); children(); }
outer() echo("leaf");
