t = [[3, 30], [1, 10], [2, 20]];
echo(lookup(1.5, t), lookup(2.5, t), lookup(0, t), lookup(4, t));
