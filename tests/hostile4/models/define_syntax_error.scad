// Run with -D 'x=[1,' (expected.json "args"): the error names the -D text, not a line past the
// end of this file (OpenSCAD's numbering of its appended "x=[1,;" line).
echo(x);
cube(1);
