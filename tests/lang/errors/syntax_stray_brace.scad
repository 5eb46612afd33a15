cube();
}
echo("x");
