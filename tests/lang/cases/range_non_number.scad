echo(["a":3], [0:"b"], [undef:1], [true:2]);
