a = 1;

/* a block comment
   over several lines */
b = missing_on_line_5;


echo(missing_on_line_8);
