echo(len([1, 2, 3]), len([[1, 2], 3]), len([0:5]), len(1), len(undef));
