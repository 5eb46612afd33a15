cube(); !sphere(); !cylinder();
