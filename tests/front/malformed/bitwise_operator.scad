// expect: 2:7: error: operator '|' is not supported (OpenSCAD 2021.01 has no bitwise operators)
a = 1 | 2;
