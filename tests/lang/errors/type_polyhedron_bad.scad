// bspcsg-args: -o {tmp}/out.stl
polyhedron(points = [[0, 0, 0], [1, 0, 0], "p"], faces = [[0, 1, 2]]);
