children();
echo($children);
