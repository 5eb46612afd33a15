// import() of a binary STL whose header promises more triangles than the file holds.
import("lib/truncated.stl");
