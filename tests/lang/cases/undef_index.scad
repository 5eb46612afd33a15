echo(undef[0], undef.x, undef[undef]);
