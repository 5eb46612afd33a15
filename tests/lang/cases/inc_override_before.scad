ov = "from main";
include <lib/override.scad>
echo(ov, get_ov());
