// 2021.01 rejects a trailing comma in a call's arguments.
echo(1, 2,);
