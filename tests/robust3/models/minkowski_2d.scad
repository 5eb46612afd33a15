// Rounded 2D plate via 2D minkowski with a circle (very common in published models).
linear_extrude(2) minkowski() { square([20, 10]); circle(2, $fn = 16); }
