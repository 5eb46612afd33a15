echo(norm([3, 4]), norm([1, 1, 1]), norm([]), norm([5]), norm([0, 0, 0]), norm([-3, -4]));
echo(norm([1, "a"]), norm(3), norm([[1, 2]]), norm([1/0, 1]));
