// A 1600 x 1600 PNG (3 KiB, within kMaxCells) makes a solid of 5.1 million vertices: such
// surfaces took minutes and gigabytes (3000 x 3000: over 30 s, 1.6 GB, still building).
surface(file = "lib/flat_1600.png");
