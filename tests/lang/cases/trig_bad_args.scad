echo(sin(), sin("a"), cos(undef), tan([1]), atan2(1), asin(true));
