use <lib/nothing_here.scad>
echo("after use");
