cube(1);
/* a comment that
 never ends
