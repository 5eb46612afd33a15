// bspcsg-args: -o {tmp}/out.stl
rotate_extrude($fn = 1e9) translate([2, 0]) square(1);
