// Exponential fan-out: 2^40 calls (OpenSCAD has no limit: hours). Each leaf burns 10^6 list
// iterations, so kMaxEvalSteps is reached after ~100 leaves, in seconds.
module m(d) { if (d > 0) { m(d - 1); m(d - 1); } else if (len([for (i = [0:999998]) if (i < 0) 1]) == 0) cube(); }
m(40);
