// bspcsg-args: -o {tmp}/out.stl
cube("big");
cube([1, 2]);
sphere(r = [1, 2]);
