// error-line: 4
// OpenSCAD reports the end of the file; bspcsg may point at the opening quote (line 4).
a = 1;
s = "never closed;
echo(s);
