// bspcsg-args: -o {tmp}/out.stl
polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 99], [0, 2, 1]]);
