echo(undef + 1, 1 - undef, undef * 2, undef / 2, undef % 2, undef ^ 2);
