// A file that includes itself.
include <include_self.scad>
echo("x");
