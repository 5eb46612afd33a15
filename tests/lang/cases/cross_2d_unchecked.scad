// cross() of two 2-vectors checks nothing: a non-number counts as 0, NaN and INF pass
// through; 3-vectors are checked element by element.
echo(cross([1, 2], [3, 4]), cross([1, "a"], [3, 4]), cross([1, 2], [3, "a"]), cross([1, true], [2, 3]));
echo(cross([1, [2]], [2, 3]), cross([1, undef], [3, 4]), cross([0 / 0, 1], [1, 1]), cross([1, 2], [3, 1 / 0]));
echo(cross([1, 2], [3, 4, 5]), cross([1, 2, 0 / 0], [1, 2, 3]), cross([1, 2, "a"], [1, 2, 3]), cross([], []));
