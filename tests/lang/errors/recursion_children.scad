// A module that passes itself to its children forever.
module m() { m() children(); }
m() cube();
