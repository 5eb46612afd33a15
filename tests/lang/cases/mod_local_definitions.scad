module m() {
  function local(x) = x * 2;
  module inner() echo("inner", local(3));
  inner();
}
m();
echo(local(1));
