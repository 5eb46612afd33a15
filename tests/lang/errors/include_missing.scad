include <this/file/does/not/exist.scad>
echo("after");
