// Polyhedron whose face refers to a point that does not exist.
polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
           faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 2, 9]]);
