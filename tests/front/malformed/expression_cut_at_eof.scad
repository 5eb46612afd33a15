// expect: 2:8: error: expected expression before end of file
a = 1 +