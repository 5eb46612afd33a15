function f() = undef;
echo(f(), f() == undef, is_undef(f()));
