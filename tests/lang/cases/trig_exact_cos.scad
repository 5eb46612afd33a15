echo(cos(0), cos(30), cos(45), cos(60), cos(90), cos(120), cos(150), cos(180));
echo(cos(240), cos(270), cos(300), cos(360), cos(-60), cos(-90), cos(450), cos(540));
