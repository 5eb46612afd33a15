// A recursive module 2000 levels deep: the fold recursed once per level and overflowed the
// main thread's stack (SIGSEGV); bspcsg now runs on a thread with a 1 GiB stack. OpenSCAD
// 2021.01 builds it: 2000 unit cubes stacked, volume 2000.
module stack(n) { if (n > 0) { translate([0, 0, 1]) stack(n - 1); } cube(1); }
stack(1999);
