// expect: 2:9: error: 'let' expression used as an operand must be put in parentheses
a = 1 + let(b = 2) b;
