include <lib/override.scad>
ov = "from main";
echo(ov, get_ov());
