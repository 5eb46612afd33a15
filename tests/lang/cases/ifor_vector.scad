intersection_for (v = [[1, 0], [0, 1]]) { echo(v); }
