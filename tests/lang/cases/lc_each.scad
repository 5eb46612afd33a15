echo([for (v = [[1, 2], [3, 4]]) each v]);
echo([each [1, 2], each "ab", each [5:6], each 7, each undef]);
echo([for (i = [1:3]) each [i, -i]]);
