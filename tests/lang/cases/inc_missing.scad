include <lib/does_not_exist.scad>
echo("still runs");
