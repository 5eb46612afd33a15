// bspcsg-args: -o {tmp}/out.stl
cylinder(h = 1, r = 1, $fn = 1e9);
