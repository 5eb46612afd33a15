echo([1, 2] + true, [true] + [true], [1, 2] * true);
