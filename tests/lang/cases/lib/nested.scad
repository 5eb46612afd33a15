// Helper: includes another helper file relative to its own folder.
include <shapes.scad>
nested_value = lib_value + 1;
