// Kernel::Kernel(Box) with every coordinate below ~3.3e-316 (m / (kGridLimit - 8) underflows to
// 0): the grid exponent is int(ceil(log2(0))) = INT_MIN and the ++e loop runs ~2^31 times (a
// hang of 10-30 s per kernel). bspcsg now refuses such models in fold.cpp (kMinModelExtent);
// the kernel itself still hangs on such a box (see README.md, 6).
cube(1e-318);
