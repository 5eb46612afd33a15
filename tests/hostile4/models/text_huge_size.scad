// A huge size is only a scale (FreeType renders at a fixed size): 6 glyphs, a box 6e6 wide.
linear_extrude(1) text("Hello", size=1e6);
