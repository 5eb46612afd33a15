echo(sqrt(16), sqrt(2), sqrt(0), sqrt(-1), exp(0), exp(1), exp(-1), ln(1), ln(exp(2)), ln(0), ln(-1));
