// norm(): a non-vector argument gives undef without a warning; a vector holding anything but
// numbers warns "Incorrect arguments to norm()" (OpenSCAD 2021.01).
echo(norm([1,"a"]));
echo(norm("a"));
echo(norm(5));
echo(norm([]));
echo(norm([[1,2]]));
echo(norm([1,undef]));
echo(norm(undef));
echo(norm([1,2],3));
echo(norm([1,true]));
echo(norm([3,4]));
echo(norm([1:3]));
echo(norm());
