// Two nested for()s within kMaxModuleForRange make 10^8 distinct nodes from one line: they held
// 7 GB after 30 s and kept growing.
for (i = [0:9998]) for (j = [0:9998]) translate([i, j, 0]) cube(0.5);
