// bspcsg-args: -o {tmp}/out.stl
linear_extrude(1) polygon(points = [[0, 0], [1, "a"], [1, 1]]);
