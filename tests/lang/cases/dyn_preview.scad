// $preview comes from the application; OpenSCAD sets it true for CSG export (see README).
echo($preview, is_bool($preview));
