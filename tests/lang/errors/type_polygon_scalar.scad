// bspcsg-args: -o {tmp}/out.stl
linear_extrude(1) polygon(points = 5);
cube();
