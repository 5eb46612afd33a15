// bspcsg-args: -o {tmp}/out.stl
translate("x") cube();
rotate(a = "q") cube();
scale(undef) cube();
multmatrix("m") cube();
