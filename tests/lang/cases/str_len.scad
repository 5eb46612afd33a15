echo(len(""), len("a"), len("hello world"), len("€€"), len(5), len(undef), len(true));
