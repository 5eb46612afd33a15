// bspcsg-args: -o {tmp}/out.stl
// Tiny $fa/$fs on a huge radius: the fragment count explodes.
linear_extrude(1) circle(r = 1e9, $fa = 0.01, $fs = 0.01);
