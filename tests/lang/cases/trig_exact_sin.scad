echo(sin(0), sin(30), sin(45), sin(60), sin(90), sin(120), sin(135), sin(150), sin(180));
echo(sin(210), sin(270), sin(330), sin(360), sin(-30), sin(-90), sin(390), sin(720), sin(1e10));
