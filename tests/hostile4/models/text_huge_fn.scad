// $fn=1e5 makes 12501 points per Bezier curve of every glyph: ~2e6 outline vertices here.
linear_extrude(1) text("Hello, world! Goodbye, world!", size=10, $fn=1e5);
