// error-line: 4
// OpenSCAD reports the end of the file; bspcsg may point at the comment's start (line 4).
a = 1;
/* this comment
never ends
echo(a);
