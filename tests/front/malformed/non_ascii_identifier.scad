// expect: 2:3: error: invalid character U+00F6 in identifier 'größe'
größe = 1;
