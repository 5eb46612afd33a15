// Comparing two undefs or two functions is "operation undefined (...)" (other type pairs say
// "undefined operation"); inside vectors an undefined element comparison makes the result
// undef even when the elements are equal. Ranges compare by (begin, step, end).
f = function(x) x;
echo(undef < undef, undef >= undef, f < f, f > f, undef == undef);
echo([undef] < [undef], [undef, 1] < [undef, 2], [f] <= [f], [1, 2] < [1, "a"]);
echo([1:2] < [1:3], [1:2] > [1:3], [1:5:2] < [1:2:3], [1:2:3] < [1:3:2], [2:1:3] < [1:1:9]);
echo([1:2] <= [1:2], [0:1:5] > [0:1:4], [[1:2]] < [[1:3]], [0 / 0, 1] < [0 / 0, 2]);
echo([f] > [f], [undef] >= [undef], [1] > ["a"], [1] >= ["a"], [1] <= ["a"], [[1]] > [["a"]]);
