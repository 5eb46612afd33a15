// expect: 2:5: error: expected expression before ';'
a = ;
