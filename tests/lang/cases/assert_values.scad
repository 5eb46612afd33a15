assert(0, "zero");
