// expect: 2:7: error: expected member name before ';'
a = v.;
