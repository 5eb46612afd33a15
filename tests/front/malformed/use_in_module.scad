// expect: 2:14: error: 'use' is only allowed at file level
module m() { use <x.scad> cube(); }
