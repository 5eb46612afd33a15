// bspcsg-args: -o {tmp}/out.stl
// An absurd fragment count: must end with an error (or a clamped result), never hang.
sphere(1, $fn = 1e9);
