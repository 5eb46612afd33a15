// linear_extrude() without a height takes a numeric first positional argument (its `file`
// slot) as the height, reading that argument a second time (2021.01). 2021.01 knows no h, v
// or segments parameter.
linear_extrude(echo("first") 5) square(1);
linear_extrude(echo("first, height given") 5, height = echo("height") 3) square(1);
linear_extrude(height = echo("height undef") undef, echo("second") 5) square(1);
linear_extrude(h = 5, v = [0, 0, 1], segments = 3) square(1);
