// Every coordinate below 2^-1048: the kernel's grid exponent came from log2(0) and its loop ran
// two billion times (a hang).
cube(1e-318);
