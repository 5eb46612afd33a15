// A text() of 5 million characters ran for minutes toward gigabytes of loaded glyphs.
s = [for (i = [1:1000]) for (j = [1:1000]) "W"];
linear_extrude(1) text(str(s));
