// bspcsg-args: -o {tmp}/out.stl
linear_extrude(height = "tall", twist = [1], slices = "s") square(1);
rotate_extrude(angle = "a") translate([1, 0]) square(1);
