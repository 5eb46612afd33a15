scale(3) import("tetra.off");
