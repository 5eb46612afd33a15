// import() of an STL that is a single triangle, not a closed solid.
import("lib/open_triangle.stl");
