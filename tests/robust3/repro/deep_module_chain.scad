// Fold crash: a recursive module 2000 levels deep (evaluation is fine: within kMaxCallDepth =
// 10000; `bspcsg deep_module_chain.scad` and --dump-csg succeed). Building the mesh overflows
// the stack in compiler/cli/fold.cpp (Lower3Uncached recursion, one frame set per DAG level):
// Release: SIGSEGV (exit 139) at 2000 levels. OpenSCAD 2021.01 builds it (2000 unit cubes
// stacked, volume 2000); at 3000 levels it stops with "Recursion detected" — an error, not a crash.
module stack(n) { if (n > 0) { translate([0, 0, 1]) stack(n - 1); } cube(1); }
stack(1999);
