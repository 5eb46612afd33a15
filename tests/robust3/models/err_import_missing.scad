// import() of a file that does not exist.
cube(2);
import("no_such_part.stl");
