echo(chr(65), chr(65, 66, 67), chr([72, 105]), chr([65:70]), chr(0x263A));
echo(chr(9731), chr(128512), chr(0), chr(-5), chr(1114112), chr(65.9), chr("A"), chr(undef));
echo(chr([65, [66, 67]]), chr(65, "x", 66));
